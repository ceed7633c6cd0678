# SPDX-License-Identifier: Apache-2.0
"""table_walk against the machine's model of a pass (lirs.program.machine.walk_pass): every variable the
walk leaves in the register file, limb for limb, for the lines and mirror centres the program computes on
drawn parts and on frames of several parts (the walk sees the whole table and picks the part's runs by
their roots; each pass after the part's moments pass, which bounds the next ones), and for random DDA
states far from any part; and its moments pass (take_part) against
machine.part_fields on every part of those frames."""

import os
import random

import cocotb
import pytest
from cocotb.triggers import RisingEdge, Timer

import simlib
import stream_tb as tb
from lirs.fixed.params import Params
from lirs.fixed.parts import connect
from lirs.fixed.stream import FrameCtrl
from lirs.program import ports
from lirs.program.build import program
from lirs.fixed.parts import part_label
from lirs.program.machine import Machine, part_fields, to_int, to_limbs, walk_pass
from test_post_frame import make_frame, pass_bound

SOURCES = ["../sim/tb_table_walk.v", "post/table_walk.v", "mult16.v", "sdp_ram.v", "lirs_check_params.v"]
MULTI = 2                                # one frame in MULTI holds several parts
MOMENT_CYCLES = 300                      # a moments pass: at most this per run of the table
CLOCK_NS = 10


def params():
    return Params(*(int(os.environ[f"PARAM_{k}"]) for k in ("MAX_W", "MAX_H", "MAX_RUNS")))


def passes(rng, p, count):
    """(table, roots, the part's root, its runs, the walk's variables before the pass, overlap?): the
    lines of the program on drawn frames (its own variables at each walk event), then random DDA states."""
    fc, m = FrameCtrl(p), Machine(program())
    out = []
    while len(out) < count:
        if rng.randrange(MULTI):
            kind = rng.choice(["plate", "blob", "centrosymmetric", "no_split"])
            fd = make_frame(rng, fc, p, kind, rng.choice([12, 40, 100]))
        else:
            fd = make_frame(rng, fc, p, "parts", 120)
        table = tuple(r[:p.MAX_RUNS] for r in fd.runs)
        if not len(table[0]) or len(fd.runs[0]) > p.MAX_RUNS:
            continue
        roots = connect(table)
        index = {run: k for k, run in enumerate(zip(*(t.tolist() for t in table)))}
        seen = []
        m.step_hook = lambda ev: seen.append((m.table, {n: m.variable(n) for n in ports.WALK_VARS},
                                              ev == "walk_overlap"))
        m.run_frame(fd, p)
        for part, v, ov in seen:
            root = int(roots[index[tuple(int(t[0]) for t in part)]])
            out.append((table, roots, root, part, v, ov))
            w = dict(v)                                   # the same part with a random line state
            w.update(walk_d=rng.randrange(1, 1 << 40), walk_qc=rng.randrange(-(1 << 20), 1 << 20))
            w.update(walk_rc=rng.randrange(w["walk_d"]), walk_r=rng.randrange(w["walk_d"]),
                     walk_q=rng.randrange(-(1 << 32), 1 << 32))
            out.append((table, roots, root, part, w, ov))
    return out[:count]


async def run_pass(dut, p, table, roots, root, v, ov, moments=False):
    """One pass over the part of `root` in the table, from the variables v; the variables after it."""
    y, a, b = table
    tram = dut.table_ram.inf.mem
    for i in range(len(y)):
        tram[i].value = (int(y[i]) << (2 * p.XW)) | (int(b[i]) << p.XW) | int(a[i])
        dut.root_ram.inf.mem[i].value = int(roots[i])
    dut.part_root.value = root
    prog = program()
    for name in v:
        loc = prog.symbols[name]
        for k, limb in enumerate(to_limbs(v[name], loc.limbs)):
            dut.regs_a.inf.mem[loc.addr + k].value = limb
            dut.regs_b.inf.mem[loc.addr + k].value = limb
    dut.n_runs.value = len(y)
    dut.with_overlap.value = int(ov)
    dut.moments.value = int(moments)
    dut.start.value = 1
    await RisingEdge(dut.clk)
    dut.start.value = 0
    bound = MOMENT_CYCLES * len(y) + 100 if moments else pass_bound(y)
    for k in range(bound // 16 + 2):
        await Timer(16 * CLOCK_NS, "ns")
        if dut.done.value == 1:
            break
    else:
        raise AssertionError(f"no end within {bound} cycles")
    run_pass.cycles = 16 * (k + 1)
    got = {}
    for name in v:
        loc = prog.symbols[name]
        got[name] = to_int([int(dut.regs_a.inf.mem[loc.addr + k].value) for k in range(loc.limbs)], loc.ty.signed)
    return got


@cocotb.test()
async def passes_equal_the_model(dut):
    p = params()
    rng = random.Random(tb.seed(dut, "passes_equal_the_model"))
    dut.start.value = 0
    await tb.start_clock(dut)
    count = 24 if simlib.level() == "quick" else 200
    for k, (table, roots, root, part, v, ov) in enumerate(passes(rng, p, count)):
        want = walk_pass(part, v, ov)
        await run_pass(dut, p, table, roots, root, {}, False, moments=True)   # the part's runs end there
        got = await run_pass(dut, p, table, roots, root, v, ov)
        assert got == want, f"pass {k}: {[(n, got[n], want[n]) for n in want if got[n] != want[n]]}"
    dut._log.info(f"{count} passes equal the model")


@cocotb.test()
async def moments_equal_the_model(dut):
    """take_part's pass: the moments (m20 and m21 six times over), box and run count of every part of
    frames of several parts and of drawn ones, added to zeros."""
    p = params()
    rng = random.Random(tb.seed(dut, "moments_equal_the_model"))
    dut.start.value = 0
    await tb.start_clock(dut)
    fc, parts, worst = FrameCtrl(p), 0, 0.0
    names = [n for n in ports.PART_VARS if n != "cut"]
    while parts < (6 if simlib.level() == "quick" else 60):
        fd = make_frame(rng, fc, p, rng.choice(["parts"] * (MULTI - 1) + ["blob"]), 100)
        table = tuple(r[:p.MAX_RUNS] for r in fd.runs)
        if not len(table[0]):
            continue
        roots = connect(table)
        index = {run: k for k, run in enumerate(zip(*(t.tolist() for t in table)))}
        for pd in part_label(fd, p):
            if not pd.count:
                continue
            root = int(roots[index[tuple(int(t[0]) for t in pd.runs)]])
            got = await run_pass(dut, p, table, roots, root, dict.fromkeys(names, 0), False, moments=True)
            want = {n: part_fields(pd)[n] for n in names}
            assert got == want, f"part {parts}: {[(n, got[n], want[n]) for n in want if got[n] != want[n]]}"
            parts += 1
            worst = max(worst, run_pass.cycles / len(pd.runs[0]))
    dut._log.info(f"{parts} parts' moments equal the model; at most {worst:.0f} cycles per run of the part")


def configs():
    out = [(2048, 2048, 4096), (64, 48, 200)]
    return out + ([(4096, 4096, 65535), (16, 16, 2), (100, 37, 8)] if simlib.level() == "full" else [])


@pytest.mark.parametrize("max_w,max_h,max_runs", configs())
def test_table_walk(max_w, max_h, max_runs):
    simlib.run("tb_table_walk", SOURCES, {"MAX_W": max_w, "MAX_H": max_h, "MAX_RUNS": max_runs},
               test_module="test_table_walk")
