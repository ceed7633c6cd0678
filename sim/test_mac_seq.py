"""mac_seq: random MAC programs, decoded from pc by the bench as post_engine decodes its microprograms,
against Python integers; done only once every result of the program is out, and never in the cycle of go."""

import os
import random

import cocotb
import pytest
from cocotb.clock import Clock
from cocotb.triggers import FallingEdge, RisingEdge, Timer

import simlib
from test_wide_mac import chains


@cocotb.test()
async def programs_match_python(dut):
    pcw, la_max, lb_max, lacc_max = (int(os.environ[f"PARAM_{k}"]) for k in ("PCW", "LA", "LB", "LACC"))
    seed = random.randrange(1 << 32)
    dut._log.info(f"seed {seed}")
    rng = random.Random(seed)
    tags = 1 << len(dut.op_tag)
    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
    dut.go.value = 0
    dut.rst.value = 1
    await RisingEdge(dut.clk)
    dut.rst.value = 0
    for prog in range(60 if simlib.level() == "quick" else 1000):
        jobs = []
        while not jobs or sum(len(ops) for _, ops, _ in jobs) > 1 << pcw:
            jobs = chains(rng, la_max, lb_max, lacc_max, rng.randrange(1, 4))
        ops = [(lacc, op, m == 0, m == len(c) - 1, t) for t, (lacc, c, _) in enumerate(jobs) for m, op in enumerate(c)]
        first = rng.randrange((1 << pcw) - len(ops) + 1)
        await FallingEdge(dut.clk)
        dut.go.value = 1
        dut.pc_first.value, dut.pc_last.value = first, first + len(ops) - 1
        await Timer(1, unit="ns")                       # the caller samples done and free beside go
        assert dut.done.value == 0 and dut.free.value == 0, f"program {prog}: done or free beside go"
        got = []
        while True:
            await FallingEdge(dut.clk)
            dut.go.value = 0
            assert not (dut.done.value == 1 and len(got) < len(jobs)), f"program {prog}: done after {got}"
            if dut.done.value == 1:
                assert dut.free.value == 1
                break
            lacc, (la, lb, a, b, neg), f, last, t = ops[min(max(int(dut.pc.value) - first, 0), len(ops) - 1)]
            dut.op_a.value = a & ((1 << (17 * la_max + 1)) - 1)
            dut.op_b.value = b & ((1 << (17 * lb_max + 1)) - 1)
            dut.op_la.value, dut.op_lb.value, dut.op_lacc.value = la, lb, lacc
            dut.op_neg.value, dut.op_first.value, dut.op_last.value = neg, f, last
            dut.op_tag.value = (prog + t) % tags
            if dut.res_valid.value == 1:
                got.append((int(dut.res_tag.value), dut.res.value.to_signed()))
        for t, ((lacc, c, expect), (rtag, res)) in enumerate(zip(jobs, got)):
            assert rtag == (prog + t) % tags, f"program {prog}, chain {t}: tag {rtag}"
            assert res == expect, f"program {prog}, chain {t} (lacc {lacc}, ops {c}): {res} != {expect}"
        assert len(got) == len(jobs), f"program {prog}: {len(got)} results for {len(jobs)} chains"


@pytest.mark.parametrize("pcw,la,lb,lacc", [(5, 6, 3, 7), (4, 2, 1, 3)])
def test_mac_seq(pcw, la, lb, lacc):
    simlib.run("mac_seq", ["mac_seq.v", "wide_mac.v", "mult18.v"], {"PCW": pcw, "LA": la, "LB": lb, "LACC": lacc},
               test_module="test_mac_seq")
