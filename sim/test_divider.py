"""divider: signed floor division against Python's // and % at the widths the core uses."""

import os
import random

import cocotb
import pytest
from cocotb.clock import Clock
from cocotb.triggers import RisingEdge

import simlib
from lirs.fixed.params import CENT_FRAC, Params


def cases(rng, num_w, den_w, quo_w, n):
    """(num, den) with |num| as large as the precondition allows, every divisor size, both signs."""
    top = (1 << (num_w - 1)) - 1
    out = [(0, 1), (-1, 1), (top, (1 << den_w) - 1), (-top - 1, (1 << den_w) - 1)]
    while len(out) < n:
        den = max(1, rng.randrange(1 << rng.randrange(1, den_w + 1)))
        lim = min(top, den * (1 << quo_w) - 1)
        u = rng.choice([lim, rng.randrange(lim + 1), rng.randrange(min(lim, den) + 1)])
        out.append((u if rng.randrange(2) else ~u, den))
    return [(a, d) for a, d in out if (a if a >= 0 else ~a) < d << quo_w]


@cocotb.test()
async def divider_matches_python(dut):
    num_w, den_w, quo_w = (int(os.environ[f"PARAM_{k}"]) for k in ("NUM_W", "DEN_W", "QUO_W"))
    seed = random.randrange(1 << 32)
    dut._log.info(f"seed {seed}")
    rng = random.Random(seed)
    n = 1000 if simlib.level() == "quick" else 30000
    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
    dut.start.value = 0
    dut.rst.value = 1
    await RisingEdge(dut.clk)
    dut.rst.value = 0
    for num, den in cases(rng, num_w, den_w, quo_w, n):
        dut.num.value = num & ((1 << num_w) - 1)
        dut.den.value = den
        dut.start.value = 1
        await RisingEdge(dut.clk)
        dut.start.value = 0
        while dut.done.value != 1:
            await RisingEdge(dut.clk)
        got = (dut.quo.value.to_signed(), int(dut.rem.value))
        assert got == (num // den, num % den), f"{num} / {den}: {got}"


def widths():
    """Centroid and line-offset divisions at the smallest, default and largest frames (quick: 3)."""
    out = []
    for p in (Params(16, 16), Params(), Params(4096, 4096)):
        out.append((p.MW(1, 0) + CENT_FRAC + 3, p.NW + 1, p.CENT_W))      # xc = (m10 2^17 + N) // 2N
        out.append((p.K_W, p.D_W, p.Q_W - 1))                             # q = K // D
    return out if simlib.level() == "full" else out[0::3] + out[5:]


@pytest.mark.parametrize("num_w,den_w,quo_w", widths())
def test_divider(num_w, den_w, quo_w):
    simlib.run("divider", ["divider.v"], {"NUM_W": num_w, "DEN_W": den_w, "QUO_W": quo_w},
               test_module="test_divider")
