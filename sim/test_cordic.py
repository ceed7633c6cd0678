"""cordic: vectoring and rotation against lirs.fixed.cordic over the whole input range."""

import random

import cocotb
from cocotb.clock import Clock
from cocotb.triggers import RisingEdge

import simlib
from lirs.fixed.cordic import cordic_rotate, cordic_vector
from lirs.fixed.params import NORM_BITS, Z_W

LIM = 1 << NORM_BITS            # normalised inputs lie in [-2^29, 2^29)


def vector_cases(rng, n):
    """Axes, diagonals, tiny and maximal values, every quadrant, then random normalised pairs."""
    m = LIM - 1
    cases = [(0, 0), (1, 0), (0, 1), (-1, 0), (0, -1), (1, 1), (-1, -1), (1, -1), (-1, 1),
             (m, 0), (-LIM, 0), (0, m), (0, -LIM), (m, m), (-LIM, -LIM), (m, -LIM), (-LIM, m),
             (-m, 1), (-m, -1), (-LIM, 1), (-LIM, -1), (3, -7), (-2, 5), (1 << 28, 1 << 28)]
    for _ in range(n):
        k = rng.randrange(NORM_BITS + 1)          # every magnitude, not only large ones
        cases.append((rng.randrange(-(1 << k), 1 << k), rng.randrange(-(1 << k), 1 << k)))
    return cases


def rotate_cases(rng, n):
    """Line angles at and around every multiple of 45 degrees, then random 28-bit angles."""
    eighth = 1 << (Z_W - 3)
    cases = [(j * eighth + d) % (1 << Z_W) for j in range(8) for d in (-1, 0, 1)]
    return cases + [rng.randrange(1 << Z_W) for _ in range(n)]


async def run_op(dut, mode, x=0, y=0, z=0):
    dut.mode.value = mode
    dut.x_in.value = x & 0xFFFFFFFF
    dut.y_in.value = y & 0xFFFFFFFF
    dut.z_in.value = z
    dut.start.value = 1
    await RisingEdge(dut.clk)
    dut.start.value = 0
    while True:
        await RisingEdge(dut.clk)
        if dut.done.value == 1:
            return dut


@cocotb.test()
async def cordic_matches_model(dut):
    seed = random.randrange(1 << 32)
    dut._log.info(f"seed {seed}")
    rng = random.Random(seed)
    n = 400 if simlib.level() == "quick" else 20000
    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
    dut.start.value = 0
    dut.rst.value = 1
    await RisingEdge(dut.clk)
    dut.rst.value = 0
    for x, y in vector_cases(rng, n):
        await run_op(dut, 0, x, y)
        got = (int(dut.z_out.value), dut.mag.value.to_signed())
        assert got == cordic_vector(x, y), f"vector({x}, {y}): {got} != {cordic_vector(x, y)}"
    for z in rotate_cases(rng, n):
        await run_op(dut, 1, z=z)
        got = (dut.c_out.value.to_signed(), dut.s_out.value.to_signed())
        assert got == cordic_rotate(z), f"rotate({z}): {got} != {cordic_rotate(z)}"


def test_cordic():
    simlib.run("cordic", ["cordic.v"], test_module="test_cordic")
