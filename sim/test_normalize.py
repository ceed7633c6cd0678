"""normalize: common power-of-two scaling of three values against lirs.fixed.cordic.normalize."""

import os
import random

import cocotb
import pytest
from cocotb.clock import Clock
from cocotb.triggers import RisingEdge

import simlib
from lirs.fixed.cordic import normalize


def signed_value(rng, w):
    """A W-bit signed value of random bit length, with the edges (0, +-1, +-2^k, extremes) likely."""
    k = rng.randrange(w - 1)
    pick = rng.randrange(6)
    if pick == 0:
        return rng.choice([0, 1, -1, (1 << (w - 1)) - 1, -(1 << (w - 1))])
    if pick == 1:
        return rng.choice([1, -1]) << k                  # powers of two: |v| = 2^k exactly
    return rng.randrange(-(1 << k), 1 << k)


def triples(rng, w, n):
    out = []
    for _ in range(n):
        shape = rng.randrange(3)
        v = [signed_value(rng, w) for _ in range(3)]
        if shape == 1:
            v[2] = 0                                     # two values (direction, c21)
        elif shape == 2:                                 # [A - C, -2B, T] with T >= both
            t = rng.randrange(1 << rng.randrange(1, w - 1))
            v = [rng.randrange(-t, t + 1), rng.randrange(-t, t + 1), t]
        out.append(v)
    return out


@cocotb.test()
async def normalize_matches_model(dut):
    w = int(os.environ["PARAM_W"])
    seed = random.randrange(1 << 32)
    dut._log.info(f"seed {seed}")
    rng = random.Random(seed)
    n = 1000 if simlib.level() == "quick" else 50000
    mask = (1 << w) - 1
    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
    dut.start.value = 0
    dut.rst.value = 1
    await RisingEdge(dut.clk)
    dut.rst.value = 0
    for v in triples(rng, w, n):
        expect, _ = normalize(v, max(abs(x) for x in v))
        dut.v0.value, dut.v1.value, dut.v2.value = (x & mask for x in v)
        dut.start.value = 1
        await RisingEdge(dut.clk)
        dut.start.value = 0
        while dut.done.value != 1:
            await RisingEdge(dut.clk)
        got = [dut.o0.value.to_signed(), dut.o1.value.to_signed(), dut.o2.value.to_signed()]
        assert got == expect, f"normalize({v}): {got} != {expect}"


@pytest.mark.parametrize("w", [16, 70, 116])
def test_normalize(w):
    simlib.run("normalize", ["normalize.v"], {"W": w}, test_module="test_normalize")
