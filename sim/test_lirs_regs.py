# SPDX-License-Identifier: Apache-2.0
"""lirs_regs (AXI4-Lite register file, SPEC 6.1) against the golden model's register map.

cocotbext-axi's AxiLiteMaster drives the bus with random pauses on all five channels (so write address
and data arrive apart, and responses are back-pressured). Expected values come from lirs.fixed.layout
(offsets, reset values, widths) and lirs.fixed.stream.FrameCtrl.write (masking to the width); CONFIG
and CAPACITY from lirs.fixed.params.Params. Every response must be OKAY. The post-frame registers are checked in
the page a SOF latches: against the writes taken at least two cycles before the SOF, the cycle in
which a latch of the register flip-flops would have seen them.
"""

import itertools
import os
import random

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge, RisingEdge, with_timeout
from cocotbext.axi import AxiLiteBus, AxiLiteMaster

import simlib
import stream_tb as tb
from lirs.fixed.layout import OPTIONAL, REGS, VERSION
from lirs.fixed.params import Params
from lirs.fixed.stream import FrameCtrl
from lirs.program.ports import OPTIONAL_PAGED

# a core built without an optional part leaves its registers unmapped offsets
REMC = int(os.environ.get("PARAM_REMC", "0"))
BUILT = {name: reg for name, reg in REGS.items() if name not in OPTIONAL or REMC}
RW = [name for name, (_, access, _, _) in BUILT.items() if access == "rw"]
STREAM_SIDE, PAGED = tb.STREAM_REGS, tb.POST_REGS + (OPTIONAL_PAGED if REMC else ())
PAGE_CYCLES = 2 * len(PAGED) + 8                     # a copy, its start and a write that goes first
OFFSETS = {off: name for name, (off, _, _, _) in BUILT.items()}
UNMAPPED = [a for a in range(0, 256, 4) if a not in OFFSETS]
PAUSE_PERIOD = 97                    # each channel's pause pattern repeats after this many cycles
# A transaction passes at most three channels one after the other (AW and W together, then B; AR, then
# R), each paused at most PAUSE_PERIOD cycles in a row (unless all 97 pauses are set: P = 0.4^97);
# lirs_regs answers within three cycles, cocotbext-axi adds a few.
AXIL_CYCLES = 3 * PAUSE_PERIOD + 32


def params():
    return Params(**{k: int(os.environ[f"PARAM_{k}"])
                     for k in ("MAX_W", "MAX_H", "MAX_RUNS", "N_LINES", "MAX_PARTS", "REMC")})



def config_word(p):
    """The CONFIG register of a core with parameters p (rtl/lirs_regs.v)."""
    return p.XW | p.YW << 4 | p.RW << 8 | p.N_LINES << 16 | VERSION << 24

class Bench:
    def __init__(self, dut, rng):
        self.dut, self.rng = dut, rng
        self.axil = AxiLiteMaster(AxiLiteBus.from_prefix(dut, "s_axil"), dut.clk, dut.rst)
        pause = random.Random(int(rng.integers(1 << 32)))
        for ch in (self.axil.write_if.aw_channel, self.axil.write_if.w_channel, self.axil.write_if.b_channel,
                   self.axil.read_if.ar_channel, self.axil.read_if.r_channel):
            ch.set_pause_generator(itertools.cycle([pause.random() < 0.4 for _ in range(PAUSE_PERIOD)]))
        self.model = FrameCtrl(params())
        self.ro = {}
        self.drive_ro()
        self.bank = 0
        dut.sof.value = 0
        dut.sof_bank.value = 0
        dut.page_bank.value = 0
        dut.page_addr.value = 0

    def drive_ro(self):
        """Random values on the read-only inputs."""
        self.ro = {"FRAMES": int(self.rng.integers(1 << 32)), "DROPPED": int(self.rng.integers(1 << 32)),
                   "STATUS": int(self.rng.integers(4))}
        self.dut.frames.value = self.ro["FRAMES"]
        self.dut.dropped.value = self.ro["DROPPED"]
        self.dut.in_frame.value = self.ro["STATUS"] & 1
        self.dut.busy.value = self.ro["STATUS"] >> 1

    def expected(self, offset):
        name = OFFSETS.get(offset)
        if name in RW:
            return self.model.regs[name]
        if name == "ID":
            return REGS["ID"][2]
        if name == "CONFIG":
            return config_word(params())
        if name == "CAPACITY":
            p = params()
            return p.MAX_PARTS | p.REMC << 8 | p.MAX_RUNS << 16
        return self.ro.get(name, 0)

    async def write(self, offset, data):
        resp = await with_timeout(self.axil.write(offset, data), AXIL_CYCLES * tb.CLK_NS, "ns")
        assert resp.resp == 0, f"write {offset:#x}: response {resp.resp}"

    async def read(self, offset):
        resp = await with_timeout(self.axil.read(offset, 4), AXIL_CYCLES * tb.CLK_NS, "ns")
        assert resp.resp == 0, f"read {offset:#x}: response {resp.resp}"
        return int.from_bytes(resp.data, "little")

    async def check_all(self):
        for offset in sorted(OFFSETS) + UNMAPPED:
            got = await self.read(offset)
            assert got == self.expected(offset), f"{offset:#04x}: got {got:#x} want {self.expected(offset):#x}"
        for name in STREAM_SIDE:
            got = int(getattr(self.dut, "cfg_" + name.lower()).value)
            assert got == self.model.regs[name], f"cfg_{name.lower()}: got {got:#x}"
        bank = await self.sof()
        await self.check_page(bank, self.model.regs)

    async def sof(self):
        """A SOF into the next bank (banks alternate); returns the bank once its page is copied."""
        bank, self.bank = self.bank, self.bank ^ 1
        await RisingEdge(self.dut.clk)
        self.dut.sof.value, self.dut.sof_bank.value = 1, bank
        await RisingEdge(self.dut.clk)
        self.dut.sof.value = 0
        await FallingEdge(self.dut.clk)
        assert (int(self.dut.page_busy.value) >> bank) & 1, "page_busy: not raised by the SOF"
        await tb.wait_for(self.dut, lambda: not (int(self.dut.page_busy.value) >> bank) & 1, PAGE_CYCLES,
                          "page copy")
        return bank

    async def check_page(self, bank, regs):
        for name in PAGED:
            word = 0
            for half in (0, 1):
                await RisingEdge(self.dut.clk)
                self.dut.page_bank.value, self.dut.page_addr.value = bank, (REGS[name][0] >> 2) << 1 | half
                await RisingEdge(self.dut.clk)
                await RisingEdge(self.dut.clk)
                await FallingEdge(self.dut.clk)
                word |= int(self.dut.page_data.value) << (16 * half)
            assert word == regs[name], f"page {bank} {name}: got {word:#x} want {regs[name]:#x}"


async def start(dut, name):
    rng = tb.make_rng(dut, name)
    dut.frames.value = 0
    dut.dropped.value = 0
    dut.in_frame.value = 0
    dut.busy.value = 0
    bench = Bench(dut, rng)
    await tb.start_clock(dut)
    return bench, rng


@cocotb.test()
async def reset_values(dut):
    bench, _ = await start(dut, "reset_values")
    await bench.check_all()


@cocotb.test()
async def words(dut):
    """Whole-word writes of random values: each register keeps its width."""
    bench, rng = await start(dut, "words")
    for _ in range(20 * tb.scale()):
        name = str(rng.choice(RW))
        value = int(rng.integers(1 << 32))
        await bench.write(REGS[name][0], value.to_bytes(4, "little"))
        bench.model.write(name, value)
    bench.drive_ro()
    await bench.check_all()


@cocotb.test()
async def byte_strobes(dut):
    """Writes of one or two bytes change only those bytes (before masking to the width)."""
    bench, rng = await start(dut, "byte_strobes")
    for _ in range(20 * tb.scale()):
        name = str(rng.choice(RW))
        lane, n = int(rng.integers(4)), int(rng.integers(1, 3))
        n = min(n, 4 - lane)
        data = rng.integers(0, 256, n, dtype=np.uint8).tobytes()
        await bench.write(REGS[name][0] + lane, data)
        old = bench.model.regs[name].to_bytes(4, "little")
        bench.model.write(name, int.from_bytes(old[:lane] + data + old[lane + n:], "little"))
    await bench.check_all()


@cocotb.test()
async def ignored_writes(dut):
    """Writes to read-only and unmapped offsets change nothing."""
    bench, rng = await start(dut, "ignored_writes")
    for name in RW:
        value = int(rng.integers(1 << 32))
        await bench.write(REGS[name][0], value.to_bytes(4, "little"))
        bench.model.write(name, value)
    targets = [off for off, name in OFFSETS.items() if name not in RW] + UNMAPPED
    for offset in targets:
        await bench.write(offset, int(rng.integers(1 << 32)).to_bytes(4, "little"))
    await bench.check_all()


@cocotb.test()
async def reset_restores(dut):
    bench, rng = await start(dut, "reset_restores")
    for name in RW:
        await bench.write(REGS[name][0], int(rng.integers(1 << 32)).to_bytes(4, "little"))
    await tb.reset(dut)
    bench.model.reset()
    await bench.check_all()


@cocotb.test()
async def pages_latch_at_sof(dut):
    """SOFs at random cycles, some back to back, many just after a write is taken, while writes and
    reads go on: each page holds the writes taken two cycles or more before its SOF (in the order
    taken), and every request is answered."""
    bench, rng = await start(dut, "pages_latch_at_sof")
    taken, sofs, clock, stop = [], [], [0], []

    async def monitor():                             # handshakes, sampled mid-cycle
        while True:
            await FallingEdge(dut.clk)
            clock[0] += 1
            if int(dut.s_axil_awvalid.value) and int(dut.s_axil_awready.value):
                strb = int(dut.s_axil_wstrb.value)
                taken.append((clock[0], int(dut.s_axil_awaddr.value), int(dut.s_axil_wdata.value), strb))
            if int(dut.sof.value):
                sofs.append((clock[0], int(dut.sof_bank.value)))

    def expected(cycle):
        model = FrameCtrl(params())
        for c, addr, data, strb in taken:
            name = OFFSETS.get(addr & ~3)
            if c <= cycle - 2 and name in RW:
                old, new = model.regs[name].to_bytes(4, "little"), data.to_bytes(4, "little")
                merged = bytes(new[i] if strb >> i & 1 else old[i] for i in range(4))
                model.write(name, int.from_bytes(merged, "little"))
        return model.regs

    async def writer():
        while not stop:
            name = str(rng.choice(PAGED + STREAM_SIDE))
            lane = int(rng.integers(4))
            data = rng.integers(0, 256, int(rng.integers(1, 5 - lane)), dtype=np.uint8).tobytes()
            await bench.write(REGS[name][0] + lane, data)
            if rng.random() < 0.3:
                await bench.read(REGS[name][0])

    mon = cocotb.start_soon(monitor())
    wr = cocotb.start_soon(writer())
    for _ in range(40 * tb.scale()):
        if rng.random() < 0.7:                       # the SOF 1 .. 3 cycles after a write is taken
            n = len(taken)
            for _ in range(AXIL_CYCLES):
                await FallingEdge(dut.clk)
                if len(taken) > n:
                    break
            await tb.cycles(dut, int(rng.integers(0, 3)))
        if rng.random() < 0.3:                       # two SOFs in consecutive cycles
            await RisingEdge(dut.clk)
            dut.sof.value, dut.sof_bank.value = 1, bench.bank
            await RisingEdge(dut.clk)
            dut.sof_bank.value = bench.bank ^ 1
            await RisingEdge(dut.clk)
            dut.sof.value = 0
            await FallingEdge(dut.clk)
            await tb.wait_for(dut, lambda: int(dut.page_busy.value) == 0, 2 * PAGE_CYCLES, "page copies")
            pair = sofs[-2:]
        else:
            await bench.sof()
            pair = sofs[-1:]
        for cycle, bank in pair:
            await bench.check_page(bank, expected(cycle))
        await tb.cycles(dut, int(rng.integers(0, 20)))
    mon.cancel()
    stop.append(True)
    await wr                                          # its last request is answered too


PARAMS = [(2048, 2048, 4096, 2, 16, 0), (16, 4096, 65535, 8, 255, 0), (100, 37, 2, 1, 1, 0), (2048, 2048, 4096, 2, 16, 1)]


@pytest.mark.parametrize("max_w,max_h,max_runs,n_lines,max_parts,remc", PARAMS)
def test_lirs_regs(max_w, max_h, max_runs, n_lines, max_parts, remc):
    simlib.run("lirs_regs", ["lirs_regs.v", "sdp_ram.v"],
               {"MAX_W": max_w, "MAX_H": max_h, "MAX_RUNS": max_runs, "N_LINES": n_lines, "MAX_PARTS": max_parts,
                "REMC": remc}, test_module="test_lirs_regs")
