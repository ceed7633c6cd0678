# SPDX-License-Identifier: Apache-2.0
"""part_label against the model (lirs.fixed.parts.part_label): on frames of several parts, specks, the
stress shapes and tables that overflow, the kept parts in order with their cut flags, the specks and
dropped counts, and for every run the root it looks up, which must gather exactly each kept part's runs."""

import os
import random

import cocotb
import numpy as np
import pytest
from cocotb.triggers import RisingEdge

import simlib
import stream_tb as tb
from lirs.fixed.cases import random_part
from lirs.fixed.core import frame_beats
from lirs.fixed.params import Params
from lirs.fixed.parts import part_label
from lirs.fixed.stream import FrameCtrl

SOURCES = ["../sim/tb_part_label.v", "post/part_label.v", "sdp_ram.v", "lirs_check_params.v"]
CYCLES_PER_RUN = 96                      # the labelling's bound per run of the table


def params():
    return Params(MAX_PARTS=int(os.environ["PARAM_MAX_PARTS"]),
                  **{k: int(os.environ[f"PARAM_{k}"]) for k in ("MAX_W", "MAX_H", "MAX_RUNS")})


def comb(w, h):
    m = np.zeros((h, w), bool)
    m[:, ::2] = True
    m[-1] = True                                     # every tooth merges on the last line
    return m


def staircase(w, h):
    m = np.zeros((h, w), bool)
    for k in range(min(w, h) // 2):
        m[2 * k:2 * k + 2, 2 * k:2 * k + 3] = True
    return m


def random_mask(rng, p):
    """Several parts and specks in a frame of the parameter set's size at most."""
    w, h = rng.randint(2, min(p.MAX_W, 120)), rng.randint(2, min(p.MAX_H, 120))
    kind = rng.random()
    if kind < 0.15:
        return comb(w, h)
    if kind < 0.25:
        return staircase(w, h)
    nrng = np.random.default_rng(rng.randrange(1 << 30))
    mask = nrng.random((h, w)) < rng.choice([0.0, 0.02, 0.3, 0.6])
    for _ in range(rng.randint(0, p.MAX_PARTS + 2)):
        if min(w, h) >= 8:
            pw, ph = rng.randint(4, max(4, w // 2)), rng.randint(4, max(4, h // 2))
            x, y = rng.randint(0, w - pw), rng.randint(0, h - ph)
            mask[y:y + ph, x:x + pw] |= random_part(nrng, pw, ph)
    return mask


async def label(dut, p, fd):
    """Run the unit on a frame's table; (parts, specks, dropped, [(root, cut)], [root of each run], cycles)."""
    y, a, b = (r[:p.MAX_RUNS] for r in fd.runs)
    for i in range(len(y)):
        dut.table_ram.inf.mem[i].value = (int(y[i]) << (2 * p.XW)) | (int(b[i]) << p.XW) | int(a[i])
    full = len(fd.runs[0]) > p.MAX_RUNS
    dut.n_runs.value = len(y)
    dut.min_blob.value = fd.regs["MIN_BLOB"]
    dut.runs_full.value = int(full)
    dut.y_f.value = int(fd.runs[0][p.MAX_RUNS]) if full else 0
    dut.start.value = 1
    await RisingEdge(dut.clk)
    dut.start.value = 0
    await RisingEdge(dut.clk)
    bound = CYCLES_PER_RUN * len(y) + 16
    cycles = 1
    while dut.done.value == 0:
        await RisingEdge(dut.clk)
        cycles += 1
        assert cycles <= bound, f"no end within {bound} cycles"
    kept = []
    for s in range(int(dut.parts.value)):
        dut.kp_addr.value = s
        for _ in range(3):
            await RisingEdge(dut.clk)
        kept.append((int(dut.kp_root.value), int(dut.kp_cut.value)))
    roots = []
    for k in range(len(y)):
        dut.rt_addr.value = k
        for _ in range(3):
            await RisingEdge(dut.clk)
        roots.append(int(dut.rt_root.value))
    return int(dut.parts.value), int(dut.specks.value), int(dut.dropped.value), kept, roots, cycles


@cocotb.test()
async def parts_equal_the_model(dut):
    p = params()
    rng = random.Random(tb.seed(dut, "parts_equal_the_model"))
    dut.start.value = 0
    dut.kp_addr.value = 0
    dut.rt_addr.value = 0
    await tb.start_clock(dut)
    fc = FrameCtrl(p)
    count = 40 if simlib.level() == "quick" else 1000
    worst = 0.0
    seen = set()
    for f in range(count):
        mask = random_mask(rng, p)
        fc.write("FRAME_H", mask.shape[0])
        fc.write("MIN_BLOB", rng.choice([0, 1, 2, 5, 16, 40]))
        (fd,) = fc.feed(*frame_beats(np.where(mask, 200, 0).astype(np.uint8)))
        want = part_label(fd, p)
        parts, specks, dropped, kept, roots, cycles = await label(dut, p, fd)
        assert (parts, specks, dropped) == (want[0].count, want[0].specks, want[0].dropped), f"frame {f}"
        y, a, b = (r[:p.MAX_RUNS] for r in fd.runs)
        for s, (root, cut) in enumerate(kept):
            got = {(int(y[k]), int(a[k]), int(b[k])) for k, r in enumerate(roots) if r == root}
            assert got == set(zip(*(v.tolist() for v in want[s].runs))), f"frame {f}, part {s}"
            assert cut == ("table_full" in want[s].flags), f"frame {f}, part {s}: cut"
        if len(y):
            worst = max(worst, cycles / len(y))
        seen |= {("dropped", dropped > 0), ("full", len(fd.runs[0]) > p.MAX_RUNS), ("parts", min(parts, 2))}
    dut._log.info(f"{count} frames equal the model; at most {worst:.1f} cycles per run; seen {sorted(seen)}")


def configs():
    out = [(2048, 2048, 4096, 16), (64, 48, 200, 4), (16, 16, 2, 1)]
    return out + ([(4096, 4096, 65535, 255), (100, 37, 60, 3)] if simlib.level() == "full" else [])


@pytest.mark.parametrize("max_w,max_h,max_runs,max_parts", configs())
def test_part_label(max_w, max_h, max_runs, max_parts):
    simlib.run("tb_part_label", SOURCES, {"MAX_W": max_w, "MAX_H": max_h, "MAX_RUNS": max_runs,
                                           "MAX_PARTS": max_parts}, test_module="test_part_label")
