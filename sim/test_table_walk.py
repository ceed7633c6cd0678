"""table_walk: overlap against lirs.fixed.post.overlap, and the split feed (every stored run once, in
walk order, with a row step between consecutive rows of a side) on random and drawn parts."""

import os
import random

import cocotb
import cv2
import numpy as np
import pytest
from cocotb.clock import Clock
from cocotb.triggers import ReadOnly, RisingEdge

import simlib
from lirs.fixed.params import Params
from lirs.fixed.post import overlap
from lirs.fixed.stream import line_runs


def part_image(rng, h, w):
    """A binary part of at most h x w: noise blobs (holes, several runs per row, empty rows) or a
    plate with holes."""
    img = np.zeros((h, w), np.uint8)
    if rng.randrange(2):
        for _ in range(rng.randrange(1, 4)):
            y0, x0 = rng.randrange(h), rng.randrange(w)
            y1, x1 = rng.randrange(y0, h) + 1, rng.randrange(x0, w) + 1
            noise = np.random.default_rng(rng.randrange(1 << 32)).random((y1 - y0, x1 - x0))
            img[y0:y1, x0:x1] |= (noise < rng.uniform(0.3, 0.9)).astype(np.uint8)
    else:
        cv2.ellipse(img, (w // 2, h // 2), (rng.randrange(1, w // 2 + 1), rng.randrange(1, h // 2 + 1)),
                    rng.uniform(0, 180), 0, 360, 1, -1)
        for _ in range(rng.randrange(4)):
            cv2.circle(img, (rng.randrange(w), rng.randrange(h)), rng.randrange(1, max(2, w // 6)), 0, -1)
    if not img.any():
        img[rng.randrange(h), rng.randrange(w)] = 1
    return img.astype(bool)


def random_table(rng, p, size):
    """Runs of a part placed anywhere in the frame, and the frame height that holds it."""
    h, w = min(size, p.MAX_H), min(size, p.MAX_W)
    r, a, b = line_runs(part_image(rng, h, w))
    y0, x0 = rng.randrange(p.MAX_H - h + 1), rng.randrange(p.MAX_W - w + 1)
    return (r + y0, a + x0, b + x0), y0 + h


def centre(rng, table):
    """(cx2, cy2): the part's own centre, or anywhere a centroid can be (in the bounding box), edges included."""
    y, a, b = table
    cnt = b - a + 1
    n = int(cnt.sum())
    choice = rng.randrange(4)
    if choice == 0:
        xc = ((int(((a + b) * cnt // 2).sum()) << 17) + n) // (2 * n)
        yc = ((int((y * cnt).sum()) << 17) + n) // (2 * n)
        return (xc + (1 << 14)) >> 15, (yc + (1 << 14)) >> 15
    ymin, ymax = int(y.min()), int(y.max())
    cy2 = rng.choice([2 * ymin, 2 * ymax, 2 * ymin + 1, 2 * ymax - 1, rng.randint(2 * ymin, 2 * ymax)])
    cy2 = min(max(cy2, 2 * ymin), 2 * ymax)
    xmin, xmax = int(a.min()), int(b.max())
    cx2 = rng.choice([2 * xmin, 2 * xmax, 2 * xmin + 1, rng.randint(2 * xmin, 2 * xmax)])
    cx2 = min(cx2, 2 * xmax)
    return cx2, cy2


def feed_tokens(table, cy2):
    """Expected per-side feed: ('run', y, xa, xb) in walk order and ('step',) between rows."""
    y, a, b = table
    ymin, ymax = int(y.min()), int(y.max())
    c = cy2 >> 1
    rows = {r: [(int(a[i]), int(b[i])) for i in np.flatnonzero(y == r)] for r in range(ymin, ymax + 1)}
    out = []
    for order, desc in ((list(range(c, ymin - 1, -1)), False), (list(range(cy2 - c, ymax + 1)), True)):
        tok = []
        for i, r in enumerate(order):
            if not (desc and r == c):                       # the centre row is fed on side A only
                tok += [("run", r, xa, xb) for xa, xb in (rows[r][::-1] if desc else rows[r])]
            if i < len(order) - 1:
                tok.append(("step",))
        out.append(tok)
    return out


async def walk(dut, p, table, height, cx2, cy2):
    y, a, b = table
    rowend = np.searchsorted(y, np.arange(height), side="right")
    dut.we_row.value = dut.we_run.value = 1
    for i in range(max(height, len(y))):
        dut.we_row.value = int(i < height)
        dut.we_run.value = int(i < len(y))
        if i < height:
            dut.wa_row.value, dut.wd_row.value = i, int(rowend[i])
        if i < len(y):
            dut.wa_run.value, dut.wd_run.value = i, (int(b[i]) << p.XW) | int(a[i])
        await RisingEdge(dut.clk)
    dut.we_row.value = dut.we_run.value = 0
    ymin, ymax = int(y.min()), int(y.max())
    c = cy2 >> 1
    dut.a_row.value, dut.a_rows.value = c, c - ymin + 1
    dut.b_row.value, dut.b_rows.value = cy2 - c, ymax - (cy2 - c) + 1
    dut.self_pair.value, dut.cx2.value = 1 - (cy2 & 1), cx2
    dut.start.value = 1
    await RisingEdge(dut.clk)
    dut.start.value = 0
    tokens, cycles = ([], []), 0
    while True:
        await RisingEdge(dut.clk)
        await ReadOnly()
        cycles += 1
        if dut.done.value == 1:
            break
        valid, step = int(dut.f_valid.value), int(dut.f_step.value)
        xa, xb, fy = int(dut.f_xa.value), int(dut.f_xb.value), int(dut.f_y.value)
        for s in range(2):
            if valid >> s & 1:
                tokens[s].append(("run", fy >> (p.YW * s) & ((1 << p.YW) - 1),
                                  xa >> (p.XW * s) & ((1 << p.XW) - 1), xb >> (p.XW * s) & ((1 << p.XW) - 1)))
            if step >> s & 1:
                tokens[s].append(("step",))
    got = int(dut.overlap.value)
    await RisingEdge(dut.clk)
    return got, list(tokens), cycles


@cocotb.test()
async def walk_matches_model(dut):
    p = Params(int(os.environ["PARAM_MAX_W"]), int(os.environ["PARAM_MAX_H"]), int(os.environ["PARAM_MAX_RUNS"]))
    seed = random.randrange(1 << 32)
    dut._log.info(f"seed {seed}")
    rng = random.Random(seed)
    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
    dut.start.value = dut.we_row.value = dut.we_run.value = 0
    dut.rst.value = 1
    await RisingEdge(dut.clk)
    dut.rst.value = 0
    count = 60 if simlib.level() == "quick" else 2000
    done = 0
    while done < count:
        table, height = random_table(rng, p, rng.choice([4, 16, 48]))
        if len(table[0]) > p.MAX_RUNS:
            continue
        cx2, cy2 = centre(rng, table)
        got, tokens, cycles = await walk(dut, p, table, height, cx2, cy2)
        expect = overlap(table, cx2, cy2)
        assert got == expect, f"overlap {got} != {expect} (cx2 {cx2}, cy2 {cy2}, table {table})"
        assert tokens == feed_tokens(table, cy2), f"feed differs (cy2 {cy2}, table {table})"
        rows = int(table[0].max() - table[0].min() + 1)
        dut._log.debug(f"{rows} rows, {len(table[0])} runs: {cycles} cycles")
        done += 1


@pytest.mark.parametrize("max_w,max_h,max_runs", [(16, 16, 64), (2048, 2048, 4096), (4096, 4096, 65535)])
def test_table_walk(max_w, max_h, max_runs):
    simlib.run("tb_table_walk", ["../sim/tb_table_walk.v", "../sim/line_table_model.v", "table_walk.v"],
               {"MAX_W": max_w, "MAX_H": max_h, "MAX_RUNS": max_runs}, test_module="test_table_walk")
