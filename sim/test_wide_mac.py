"""wide_mac: chains of signed limb products against Python integers, ops back to back and spaced."""

import os
import random

import cocotb
import pytest
from cocotb.clock import Clock
from cocotb.triggers import ReadOnly, RisingEdge

import simlib


def operand(rng, limbs):
    """A signed value of 17 limbs + 1 bits at most, of random length, extremes included."""
    w = 17 * limbs + 1
    k = rng.randrange(1, w)
    return rng.choice([-(1 << (w - 1)), (1 << (w - 1)) - 1, rng.randrange(-(1 << k), 1 << k)])


def chains(rng, la_max, lb_max, lacc_max, n):
    out = []
    for _ in range(n):
        lacc = rng.randrange(3, lacc_max + 1)
        ops = []
        for _ in range(rng.randrange(1, 6)):
            la, lb = rng.randrange(1, la_max + 1), rng.randrange(1, lb_max + 1)
            ops.append((la, lb, operand(rng, la), operand(rng, lb), rng.randrange(2)))
        total = sum((-1 if neg else 1) * a * b for _, _, a, b, neg in ops) % (1 << (17 * lacc))
        out.append((lacc, ops, total - (total >> (17 * lacc - 1) << (17 * lacc))))
    return out


@cocotb.test()
async def mac_matches_python(dut):
    la_max, lb_max, lacc_max = (int(os.environ[f"PARAM_{k}"]) for k in ("LA", "LB", "LACC"))
    seed = random.randrange(1 << 32)
    dut._log.info(f"seed {seed}")
    rng = random.Random(seed)
    jobs = chains(rng, la_max, lb_max, lacc_max, 300 if simlib.level() == "quick" else 10000)
    got = []

    async def monitor():
        while True:
            await RisingEdge(dut.clk)
            await ReadOnly()
            if dut.res_valid.value == 1:
                got.append((int(dut.res_tag.value), dut.res.value.to_signed()))

    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
    dut.op_valid.value = 0
    dut.rst.value = 1
    await RisingEdge(dut.clk)
    dut.rst.value = 0
    await RisingEdge(dut.clk)
    cocotb.start_soon(monitor())
    for tag, (lacc, ops, _) in enumerate(jobs):
        for m, (la, lb, a, b, neg) in enumerate(ops):
            while rng.randrange(4) == 0:                 # sometimes leave a gap
                dut.op_valid.value = 0
                await RisingEdge(dut.clk)
            dut.op_valid.value = 1
            dut.op_a.value = a & ((1 << (17 * la_max + 1)) - 1)
            dut.op_b.value = b & ((1 << (17 * lb_max + 1)) - 1)
            dut.op_la.value, dut.op_lb.value, dut.op_lacc.value = la, lb, lacc
            dut.op_neg.value, dut.op_first.value, dut.op_last.value = neg, m == 0, m == len(ops) - 1
            dut.op_tag.value = tag % (1 << len(dut.op_tag))
            while True:
                await ReadOnly()
                ready = dut.op_ready.value == 1
                await RisingEdge(dut.clk)
                if ready:
                    break
    dut.op_valid.value = 0
    while dut.idle.value != 1 or len(got) < len(jobs):
        await RisingEdge(dut.clk)
    for tag, ((lacc, ops, expect), (rtag, res)) in enumerate(zip(jobs, got)):
        assert rtag == tag % (1 << len(dut.op_tag)), f"chain {tag}: tag {rtag}"
        assert res == expect, f"chain {tag} (lacc {lacc}, ops {ops}): {res} != {expect}"


@pytest.mark.parametrize("la,lb,lacc", [(6, 3, 7), (2, 1, 3)])
def test_wide_mac(la, lb, lacc):
    simlib.run("wide_mac", ["wide_mac.v", "mult18.v"], {"LA": la, "LB": lb, "LACC": lacc}, test_module="test_wide_mac")
