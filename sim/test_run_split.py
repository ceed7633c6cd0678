"""run_split: P/Q counts and sums of random tables and lines against lirs.fixed.post.run_split.

The runs are fed in the table walk's order (side A rows c, c-1, .. ymin ascending in x, side B rows
c + b_off .. ymax descending; the centre row once when b_off = 0), with random stalls per side.
"""

import os
import random

import cocotb
import numpy as np
import pytest
from cocotb.clock import Clock
from cocotb.triggers import ReadOnly, RisingEdge

import simlib
from lirs.fixed.params import Params
from lirs.fixed.post import run_split

K_LINE = 431686                  # K 2^18: the largest |C|, |S| of cordic_rotate


def random_table(rng, p, rows, max_runs_per_row):
    """Runs (y, xa, xb) in stream order: rows y0 .. y0 + rows - 1, 0..max runs each, some rows empty."""
    w = p.MAX_W
    y0 = rng.randrange(p.MAX_H - rows + 1)
    out = []
    for y in range(y0, y0 + rows):
        n = rng.randrange(max_runs_per_row + 1)
        if y in (y0, y0 + rows - 1):
            n = max(n, 1)                                  # ymin, ymax are rows of the part
        cuts = sorted(rng.sample(range(w + 1), min(2 * n, w)))
        for a, b in zip(cuts[0::2], cuts[1::2]):
            if b > a:
                out.append((y, a, b - 1))
    return tuple(np.array(v, dtype=np.int64) for v in zip(*out))


def random_line(rng, p, table):
    """(C, S, N, m10, m01): any direction or the hard ones, centroid inside the frame or the part."""
    n = rng.randrange(1, 1 << (p.NW - 1))
    kind = rng.randrange(6)
    if kind == 0:                                          # tilted horizontal (S = 0 -> 1)
        c, s = rng.choice([-K_LINE, K_LINE, rng.randrange(-K_LINE, K_LINE)]), 1
    elif kind == 1:                                        # near vertical
        c, s = rng.randrange(-3, 4), rng.randrange(K_LINE - 5, K_LINE + 1)
    elif kind == 2:                                        # exact 45 degrees: many pixels on the line
        s = rng.randrange(1, K_LINE)
        c = rng.choice([s, -s])
    else:
        c, s = rng.randrange(-K_LINE, K_LINE + 1), rng.randrange(1, K_LINE + 1)
    y, a, b = table
    if rng.randrange(2):                                   # centroid on a pixel of the table
        i = rng.randrange(len(y))
        xc, yc = rng.randint(int(a[i]), int(b[i])), int(y[i])
        m10, m01 = n * xc, n * yc
    else:                                                  # anywhere in the frame
        m10, m01 = rng.randrange(n * (p.MAX_W - 1) + 1), rng.randrange(n * (p.MAX_H - 1) + 1)
    return c, s, n, m10, m01


def side_events(table, c, b_off):
    """Per side: one (valid, xa, xb, y, step) per cycle in walk order."""
    y, a, b = table
    ymin, ymax = int(y.min()), int(y.max())
    rows = {r: [(int(a[i]), int(b[i])) for i in np.flatnonzero(y == r)] for r in range(ymin, ymax + 1)}
    out = []
    for order, last, desc in ((range(c, ymin - 1, -1), ymin, False), (range(c + b_off, ymax + 1), ymax, True)):
        ev = []
        for r in order:
            runs = rows[r][::-1] if desc else rows[r]
            skip = desc and b_off == 0 and r == c           # the centre row is split on side A only
            cells = [(not skip, xa, xb, r, False) for xa, xb in runs] or [(False, 0, 0, r, False)]
            v, xa, xb, _, _ = cells[-1]
            cells[-1] = (v, xa, xb, r, r != last)
            ev.extend(cells)
        out.append(ev)
    return out


async def split_once(dut, p, rng, table, line, c, b_off):
    cc, s, n, m10, m01 = line
    dut.ld_d.value = s * n
    dut.ld_cn.value = (cc * n) & ((1 << (p.NW + 20)) - 1)
    dut.ld_k.value = (s * m10 + cc * (m01 - n * c)) & ((1 << p.K_W) - 1)
    dut.ld_boff.value = b_off
    dut.load.value = 1
    await RisingEdge(dut.clk)
    dut.load.value = 0
    await RisingEdge(dut.clk)                              # reads after an edge see the cycle before it
    while dut.ready.value != 1:
        await RisingEdge(dut.clk)
    xw, yw = p.XW, p.YW
    queues = side_events(table, c, b_off)
    while any(queues):
        valid = step = xa = xb = yy = 0
        for side, q in enumerate(queues):
            if q and rng.randrange(5):
                v, a, b, r, st = q.pop(0)
                valid |= v << side
                step |= st << side
                xa |= a << (xw * side)
                xb |= b << (xw * side)
                yy |= r << (yw * side)
        dut.f_valid.value, dut.f_step.value = valid, step
        dut.f_xa.value, dut.f_xb.value, dut.f_y.value = xa, xb, yy
        await RisingEdge(dut.clk)
    dut.f_valid.value = dut.f_step.value = 0
    await RisingEdge(dut.clk)
    await ReadOnly()
    while dut.idle.value != 1:
        await RisingEdge(dut.clk)
        await ReadOnly()
    nw, uw = p.NW, p.NW + p.YW + 1
    g = [(int(dut.g.value) >> (nw * k)) & ((1 << nw) - 1) for k in range(2)]
    u = [(int(dut.u.value) >> (uw * k)) & ((1 << uw) - 1) for k in range(2)]
    u = [v - ((v >> (uw - 1)) << uw) for v in u]
    nz, xz, yz = int(dut.nz.value), int(dut.xz.value), int(dut.yz.value)
    y, a, b = table
    cnt = b - a + 1
    tot_n, tot_x, tot_y = int(cnt.sum()), int(((a + b) * cnt // 2).sum()), int((y * cnt).sum())
    np_, xp = g[0] + g[1], int(dut.xp.value)
    yp = int(y.min()) * g[0] + int(y.max()) * g[1] + u[0] + u[1]
    got = {"NP": np_, "XP": xp, "YP": yp, "NQ": tot_n - np_ - nz, "XQ": tot_x - xp - xz, "YQ": tot_y - yp - yz}
    await RisingEdge(dut.clk)
    return got


@cocotb.test()
async def split_matches_model(dut):
    p = Params(int(os.environ["PARAM_MAX_W"]), int(os.environ["PARAM_MAX_H"]))
    seed = random.randrange(1 << 32)
    dut._log.info(f"seed {seed}")
    rng = random.Random(seed)
    quick = simlib.level() == "quick"
    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
    dut.load.value = dut.f_valid.value = dut.f_step.value = 0
    dut.rst.value = 1
    await RisingEdge(dut.clk)
    dut.rst.value = 0
    # single runs (per-run values), then whole tables of up to 40 rows with several runs per row
    for rows, per_row, count in ((1, 1, 300 if quick else 5000), (40, 4, 60 if quick else 2000)):
        for _ in range(count):
            table = random_table(rng, p, min(rows, p.MAX_H), per_row)
            c = rng.randint(int(table[0].min()), int(table[0].max()))
            b_off = rng.randrange(2) if c < int(table[0].max()) else 0
            line = random_line(rng, p, table)
            cc, s, n, m10, m01 = line
            expect = run_split(table, {"C": cc, "S": s, "D": s * n}, {"m00": n, "m10": m10, "m01": m01})
            got = await split_once(dut, p, rng, table, line, c, b_off)
            assert got == expect, f"line {line}, c {c}, b_off {b_off}, table {table}: {got} != {expect}"


@pytest.mark.parametrize("max_w,max_h", [(16, 16), (2048, 2048), (4096, 4096)])
def test_run_split(max_w, max_h):
    simlib.run("run_split", ["run_split.v", "divider.v", "mult18.v"], {"MAX_W": max_w, "MAX_H": max_h},
               test_module="test_run_split")
