# SPDX-License-Identifier: Apache-2.0
"""The whole core, lirs_core, against the golden model: every word of every record.

The video stream pauses at random, the record sink applies random backpressure, registers go over
AXI4-Lite at their positions in the stream. Stimulus: constrained-random frames with random
configurations (random_frames), the widest and the tallest frames of the parameters with parts in the
far corner and far from the origin (stream_tb.edge_masks), frames of 0 to MAX_PARTS + 1 parts and specks
(parts_frames), the shapes that stress the labelling (stress_frames), library workpieces (scene_frames),
every fault of SPEC 3.1 (fault_cases), all back to back; a core built with REMC gets a random correction
matrix before each frame (with_remc). LIRS_SEED replays a run.
"""

import copy
import itertools
import os

import cocotb
import pytest
from cocotb.triggers import Event, FallingEdge, RisingEdge, Timer, with_timeout
from cocotbext.axi import AxiLiteBus, AxiLiteMaster, AxiStreamBus, AxiStreamSink

import simlib
import stream_tb as tb
from lirs.fixed.cases import (fault_cases, frame_events, gray_frame, parts_frames, random_config, random_frames,
                              random_part, scene_frames, stress_frames, with_remc)
from lirs.fixed.core import Core
from lirs.fixed.layout import REGS, RECORD_WORDS
from lirs.fixed.params import Params
from lirs import synth
from test_post_frame import latency_bound

AXIL_CYCLES = 64                     # an AXI4-Lite access without pauses: lirs_regs answers within three cycles


def core_params():
    p = tb.params()
    return Params(p.MAX_W, p.MAX_H, p.MAX_RUNS, int(os.environ["PARAM_N_LINES"]), int(os.environ["PARAM_MAX_PARTS"]),
                  int(os.environ["PARAM_REMC"]))


def edge_frames(rng, p):
    """Events of stream_tb.edge_masks' frames, in random configurations."""
    events = []
    for mask in tb.edge_masks(rng, p):
        regs = random_config(rng, p, mask.shape[0])
        events += frame_events(gray_frame(rng, mask, regs), regs)
    return events


def stimulus(rng, p):
    """Events of the run, the records the golden model expects, their count after each event, the model."""
    seed = int(rng.integers(1 << 31))
    events = random_frames(seed, 40 * tb.scale(), p, max_size=48)
    events += edge_frames(rng, p)
    events += parts_frames(seed, 10 * tb.scale(), p, max_size=min(p.MAX_W, p.MAX_H, 120))
    if p.MAX_W >= 200 and p.MAX_H >= 200:
        events += stress_frames()
        events += scene_frames("plate", (17.0, 200.5), (120,), seed) + scene_frames("key", (300.0,), (90,), seed)
    for case in fault_cases(p).values():
        events += case
    if p.REMC:
        events = with_remc(events, rng)
    model = Core(p)
    expected, counts = [], []
    for ev in events:
        if ev[0] == "write":
            model.write(ev[1], ev[2])
        elif ev[0] == "reset":
            model.reset()
        else:
            expected += [r.words for r in model.feed(*ev[1:])]
        counts.append(len(expected))
    return events, expected, counts, model


async def receive(sink, records):
    while True:
        frame = await sink.recv()
        words = [int.from_bytes(frame.tdata[i:i + 4], "little") for i in range(0, len(frame.tdata), 4)]
        records.append(words)


async def axil_access(coro):
    return await with_timeout(coro, AXIL_CYCLES * tb.CLK_NS, "ns")


async def wait_count(items, n, bound, what):
    """len(items) reaches n within bound cycles (checked every 64: the post-frame stage is slow)."""
    for _ in range(bound // 64 + 1):
        if len(items) >= n:
            return
        await Timer(64 * tb.CLK_NS, "ns")
    assert len(items) >= n, f"{len(items)} {what} after {bound} cycles, want {n}"


async def wait_status(axil, mask, bound, what):
    """STATUS & mask reads 0 within bound cycles."""
    for _ in range(bound // AXIL_CYCLES + 1):
        if not await axil_access(axil.read_dword(REGS["STATUS"][0])) & mask:
            return
    assert False, f"{what} {bound} cycles after the last record"


@cocotb.test()
async def records_equal_the_model(dut):
    rng = tb.make_rng(dut, "lirs_core")
    p = core_params()
    await tb.start_clock(dut)
    axil = AxiLiteMaster(AxiLiteBus.from_prefix(dut, "s_axil"), dut.clk, dut.rst)
    sink = AxiStreamSink(AxiStreamBus.from_prefix(dut, "m_axis_rec"), dut.clk, dut.rst)
    sink.set_pause_generator(itertools.cycle([int(v) for v in rng.random(97) < 0.3]))
    # The post-frame stage takes at most latency_bound(p) cycles per frame (the program, one pass over a
    # full table per candidate line, the record; the 30 % sink pauses are within its record term's
    # margin); it works on one frame while the other bank fills. So a SOF waits for a bank, and the
    # records of the beats sent so far come, within two frames' latency_bound.
    bound = 2 * latency_bound(p)
    video = tb.Video(dut, rng, 0.1, bound)
    records = []
    cocotb.start_soon(receive(sink, records))
    events, expected, counts, model = stimulus(rng, p)

    async def settle(n):
        """n records out, the post-frame stage idle (STATUS bit 1), and not one record more."""
        await wait_count(records, n, bound, "records")
        await wait_status(axil, 2, bound, "post-frame stage still busy")
        await Timer(8 * tb.CLK_NS, "ns")
        assert len(records) == n, f"{len(records)} records, want {n}"

    since_reset = 0                   # records before the last reset (FRAMES counts from the reset)
    for i, ev in enumerate(events):
        if ev[0] == "write":
            await axil_access(axil.write_dword(REGS[ev[1]][0], ev[2]))
        elif ev[0] == "reset":
            # a reset abandons records in flight (SPEC 3.1.1): reset once they are all out
            await settle(counts[i])
            await tb.reset(dut)
            since_reset = counts[i]
        else:
            await video.send(*ev[1:])
    await settle(len(expected))
    for i, (got, want) in enumerate(zip(records, expected)):
        assert len(got) == RECORD_WORDS and got == want, f"record {i}"
    assert video.bad_stalls == 0
    assert await axil_access(axil.read_dword(REGS["DROPPED"][0])) == model.dropped
    assert await axil_access(axil.read_dword(REGS["FRAMES"][0])) == len(expected) - since_reset
    dut._log.info(f"{len(expected)} records equal the model")


class RecordPort:
    """The record sink, its tready under the test's control: it takes words while fewer than limit
    have come (None: no limit); it wakes at tvalid."""

    def __init__(self, dut):
        self.dut, self.limit, self.words = dut, None, []           # words: (tdata, tlast)
        self.more = Event()
        dut.m_axis_rec_tready.value = 0
        cocotb.start_soon(self.run())

    def allow(self, limit):
        self.limit = limit
        self.more.set()

    def records(self, start=0):
        out, cur = [], []
        for word, last in self.words[start:]:
            cur.append(word)
            if last:
                out.append(cur)
                cur = []
        return out + ([cur] if cur else [])

    async def run(self):
        dut = self.dut
        while True:
            if dut.m_axis_rec_tvalid.value != 1:
                await RisingEdge(dut.m_axis_rec_tvalid)
            await FallingEdge(dut.clk)
            if self.limit is not None and len(self.words) >= self.limit:
                dut.m_axis_rec_tready.value = 0
                self.more.clear()
                await self.more.wait()
                continue
            dut.m_axis_rec_tready.value = 1
            await RisingEdge(dut.clk)
            if dut.m_axis_rec_tvalid.value == 1:
                self.words.append((int(dut.m_axis_rec_tdata.value), int(dut.m_axis_rec_tlast.value)))


@cocotb.test()
async def reset_while_a_record_leaves(dut):
    """A reset while a record leaves (the sink stopped after its first words), the next frame closed
    behind it and a third one streaming: none of the three gives a record or a word more (SPEC 3.1.1),
    STATUS shows the post-frame stage busy during the reset and idle within 12 cycles of it (SPEC 6.1),
    FRAMES, DROPPED and STATUS read 0, and the next frames give the model's records from frame id 0."""
    rng = tb.make_rng(dut, "reset_while_a_record_leaves")
    p = core_params()
    await tb.start_clock(dut)
    axil = AxiLiteMaster(AxiLiteBus.from_prefix(dut, "s_axil"), dut.clk, dut.rst)
    port = RecordPort(dut)
    bound = 2 * latency_bound(p)
    video = tb.Video(dut, rng, 0.1, bound)
    model = Core(p)
    expected = []

    def frame():
        """A frame that gives the model one record (the counts below are per frame)."""
        while True:
            h, w = (int(rng.integers(6, min(32, n) + 1)) for n in (p.MAX_H, p.MAX_W))
            regs = random_config(rng, p, h)
            events = frame_events(gray_frame(rng, random_part(rng, w, h), regs), regs)
            trial = copy.deepcopy(model)
            for ev in events:
                if ev[0] == "write":
                    trial.write(ev[1], ev[2])
            if len(trial.feed(*events[-1][1:])) == 1:
                return events

    async def play(events, beats=None):
        """Register writes and beats (the first `beats` of them if given) to the core and the model."""
        for ev in events:
            if ev[0] == "write":
                await axil_access(axil.write_dword(REGS[ev[1]][0], ev[2]))
                model.write(ev[1], ev[2])
            else:
                data, user, last = (a[:beats] for a in ev[1:])
                await video.send(data, user, last)
                expected.extend(r.words for r in model.feed(data, user, last))

    async def read(name):
        return await axil_access(axil.read_dword(REGS[name][0]))

    # one record out, the next stopped after k words with tvalid high, one frame behind it, one open
    k = int(rng.integers(1, RECORD_WORDS))
    port.allow(RECORD_WORDS + k)
    await play([("beats",) + tb.junk(rng, int(rng.integers(1, 6)))])
    for _ in range(3):
        await play(frame())
    f3 = frame()
    await play(f3, int(rng.integers(2, len(f3[-1][1]))))
    await wait_count(port.words, RECORD_WORDS + k, bound, "record words")
    await tb.wait_for(dut, lambda: dut.m_axis_rec_tvalid.value == 1, 16, "the record's next word")
    assert len(expected) == 3, "the model closed three frames"
    # up to about one post-frame program (33 000 cycles): the frame behind in work or its record done
    await Timer(int(rng.integers(0, 50000)) * tb.CLK_NS, "ns")
    assert port.records() == [expected[0], expected[1][:k]], "the words before the reset"
    assert [await read(r) for r in ("FRAMES", "DROPPED")] == [1, model.dropped] and model.dropped
    assert await read("STATUS") == 3, "a frame streams and the post-frame stage is busy"

    await tb.reset(dut, int(rng.integers(1, 4)))
    assert dut.busy.value == 1, "STATUS bit 1 during the reset"
    model.reset()
    expected.clear()
    await tb.cycles(dut, 1)
    assert not dut.m_axis_rec_tvalid.value, "a record word after the reset"
    await tb.wait_for(dut, lambda: dut.busy.value == 0, 11, "STATUS bit 1 within 12 cycles of the reset (SPEC 6.1)")
    assert [await read(r) for r in ("FRAMES", "DROPPED", "STATUS")] == [0, 0, 0], "FRAMES, DROPPED, STATUS"
    before = len(port.words)
    port.allow(None)
    for _ in range(2):
        await play(frame())
    await wait_count(port.words, before + 2 * RECORD_WORDS, bound, "record words")
    await Timer(8 * tb.CLK_NS, "ns")
    got = port.records(before)
    assert got == expected, "the records after the reset"
    assert [r[0] >> 16 for r in got] == [0, 1], "frame ids after the reset"
    assert [await read(r) for r in ("FRAMES", "DROPPED")] == [2, model.dropped]
    await wait_status(axil, 0xFFFFFFFF, bound, "STATUS not idle")


# the REMC build's run (its post-frame program passes over each part's runs, ~13 minutes): make sim only
@pytest.mark.parametrize("MAX_W, MAX_H, MAX_RUNS, N_LINES, MAX_PARTS, REMC",
                         [(2048, 2048, 4096, 2, 16, 0), (64, 48, 40, 3, 3, 0)]
                         + ([(2048, 2048, 4096, 2, 16, 1)] if simlib.level() == "full" else []))
def test_lirs_core(MAX_W, MAX_H, MAX_RUNS, N_LINES, MAX_PARTS, REMC):
    sources = [str(simlib.REPO / s) for s in synth.CORE_SOURCES]
    simlib.run("lirs_core", sources, dict(MAX_W=MAX_W, MAX_H=MAX_H, MAX_RUNS=MAX_RUNS, N_LINES=N_LINES,
                                          MAX_PARTS=MAX_PARTS, REMC=REMC))
