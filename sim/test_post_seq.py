# SPDX-License-Identifier: Apache-2.0
"""post_seq, the post-frame engine, on random programs: after each program the whole register file equals
the Python machine's (lirs.program.machine), which equals Python's integers (tests/test_program.py).

Each program of lirs.program.randprog (every operator and builtin on signed and unsigned values of 1 to 56
bits) is compiled, written into the engine's program ROM and register file through the simulator, and
run from reset until it sends its record; the engine's events are answered at random delays.
"""

import random

import cocotb
import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import FallingEdge, RisingEdge, Timer, with_timeout

import simlib
import stream_tb as tb
from lirs.program import isa
from lirs.program.compiler import Compiler
from lirs.program.machine import Machine
from lirs.program.randprog import random_listing

SOURCES = ["post/post_seq.v", "mult16.v", "sdp_ram.v"]
PROG_DEPTH, REGS_DEPTH = 512, 1024
CLOCK_NS = 10


def compile_text(src):
    first = Compiler(src)
    first.compile()
    return Compiler(src, consts=sorted(first.consts)).compile()


def memory(dut, ram):
    return getattr(dut, ram).inf.mem


async def run_program(dut, rng, prog, regs, cycles):
    """Load prog and the register file regs, run it until send_record, failing if an event does not come
    within `cycles`; the register file afterwards."""
    dut.rst.value = 1
    rom, ra, rb = memory(dut, "u_rom"), memory(dut, "u_ra"), memory(dut, "u_rb")
    for i in range(PROG_DEPTH):
        rom[i].value = prog.words[i] if i < len(prog.words) else 0
    for i in range(REGS_DEPTH):
        ra[i].value = regs[i]
        rb[i].value = regs[i]
    for _ in range(3):
        await RisingEdge(dut.clk)
    dut.rst.value = 0
    steps = 0
    while True:                                      # answer every event, send_record ends the program
        await with_timeout(RisingEdge(dut.ev_valid), cycles * CLOCK_NS, "ns")
        code = int(dut.ev_code.value)
        await Timer(rng.randrange(1, 30) * 10, "ns")
        await FallingEdge(dut.clk)
        dut.ev_ready.value = 1
        await FallingEdge(dut.clk)
        dut.ev_ready.value = 0
        steps += 1
        if isa.EVENTS[code] == "send_record":
            break
        assert steps < 10, f"the program loops (events {code})"
    return [int(ra[i].value) for i in range(REGS_DEPTH)]


@cocotb.test()
async def random_programs_equal_the_machine(dut):
    rng = random.Random(tb.seed(dut, "random_programs_equal_the_machine"))
    Clock(dut.clk, CLOCK_NS, unit="ns").start()
    dut.ev_ready.value = 0
    dut.in_data.value = 0
    count = 12 if simlib.level() == "quick" else 200
    for k in range(count):
        src, want = random_listing(np.random.default_rng(rng.randrange(1 << 32)), n_stmts=rng.choice([20, 40, 60]))
        prog = compile_text(src)
        assert len(prog.words) <= PROG_DEPTH
        noise = [rng.randrange(1 << 16) for _ in range(REGS_DEPTH)]     # the variables start as noise
        regs = [prog.regs_init[i] if i in prog.constants else noise[i] for i in range(REGS_DEPTH)]
        m = Machine(prog)
        m.regs = list(regs)
        m.run()
        # the machine's instruction count bounds the engine: each at most 12 cycles of overhead and 72
        # slots (as test_post_frame.cycle_bound), plus reset
        got = await run_program(dut, rng, prog, regs, 84 * m.steps + 100)
        assert {name: m.variable(name) for name in want} == want
        diff = [i for i in range(REGS_DEPTH) if got[i] != m.regs[i]]
        assert not diff, f"program {k}: limbs {diff[:8]} differ, e.g. rtl {got[diff[0]]} machine {m.regs[diff[0]]}"
    dut._log.info(f"{count} programs equal the machine")


def test_post_seq():
    simlib.run("post_seq", SOURCES, {"PROG_DEPTH": PROG_DEPTH, "REGS_DEPTH": REGS_DEPTH}, test_module="test_post_seq")
