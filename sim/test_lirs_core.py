# SPDX-License-Identifier: Apache-2.0
"""The whole core, lirs_core, against the golden model: every word of every record.

The video stream pauses at random, the record sink applies random backpressure, registers go over
AXI4-Lite at their positions in the stream. Stimulus: constrained-random frames with random
configurations (random_frames), library workpieces (scene_frames), every fault of SPEC 3.1
(fault_cases), all back to back. LIRS_SEED replays a run.
"""

import itertools

import cocotb
import pytest
from cocotb.triggers import RisingEdge
from cocotbext.axi import AxiLiteBus, AxiLiteMaster, AxiStreamBus, AxiStreamSink

import simlib
from lirs.fixed.cases import fault_cases, random_frames, scene_frames
from lirs.fixed.core import Core
from lirs.fixed.layout import REGS, RECORD_WORDS
from lirs.fixed.params import Params
from lirs import synth
from stream_tb import Video, make_rng, params, reset, start_clock

PARAMS = ("MAX_W", "MAX_H", "MAX_RUNS", "N_LINES")


def core_params():
    import os
    p = params()
    return Params(p.MAX_W, p.MAX_H, p.MAX_RUNS, int(os.environ.get("PARAM_N_LINES", 2)))


def stimulus(rng, p):
    """Events of the run, the records the golden model expects, their count after each event, the model."""
    quick = simlib.level() == "quick"
    seed = int(rng.integers(1 << 31))
    events = random_frames(seed, 40 if quick else 1000, p, max_size=48 if quick else 96)
    if p.MAX_W >= 200 and p.MAX_H >= 200:
        events += scene_frames("plate", (17.0, 200.5), (120,), seed) + scene_frames("key", (300.0,), (90,), seed)
    for case in fault_cases(p).values():
        events += case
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


@cocotb.test()
async def records_equal_the_model(dut):
    rng = make_rng(dut, "lirs_core")
    p = core_params()
    await start_clock(dut)
    axil = AxiLiteMaster(AxiLiteBus.from_prefix(dut, "s_axil"), dut.clk, dut.rst)
    sink = AxiStreamSink(AxiStreamBus.from_prefix(dut, "m_axis_rec"), dut.clk, dut.rst)
    sink.set_pause_generator(itertools.cycle([int(v) for v in rng.random(97) < 0.3]))
    video = Video(dut, rng, idle=0.1)
    records = []
    cocotb.start_soon(receive(sink, records))
    events, expected, counts, model = stimulus(rng, p)
    # no record waits longer than a pass over the table per beat sent, with margin: a hang fails
    bound = 20000 + 200 * sum(len(ev[1]) for ev in events if ev[0] not in ("write", "reset"))

    async def wait_records(n):
        for _ in range(bound):
            if len(records) >= n:
                return
            await RisingEdge(dut.clk)
        assert False, f"{len(records)} records after {bound} cycles, want {n}"

    since_reset = 0                   # records before the last reset (FRAMES counts from the reset)
    for i, ev in enumerate(events):
        if ev[0] == "write":
            await axil.write_dword(REGS[ev[1]][0], ev[2])
        elif ev[0] == "reset":
            # a reset abandons records in flight (SPEC 3.1.1): reset once they are all out
            await wait_records(counts[i])
            await reset(dut)
            since_reset = counts[i]
        else:
            await video.send(*ev[1:])
    await wait_records(len(expected))
    assert len(records) == len(expected)
    for i, (got, want) in enumerate(zip(records, expected)):
        assert len(got) == RECORD_WORDS and got == want, f"record {i}"
    assert video.bad_stalls == 0
    assert await axil.read_dword(REGS["DROPPED"][0]) == model.dropped
    assert await axil.read_dword(REGS["FRAMES"][0]) == len(expected) - since_reset
    dut._log.info(f"{len(expected)} records equal the model")


@pytest.mark.parametrize("MAX_W, MAX_H, MAX_RUNS, N_LINES", [(2048, 2048, 4096, 2), (64, 48, 40, 3)])
def test_lirs_core(MAX_W, MAX_H, MAX_RUNS, N_LINES):
    sources = [str(simlib.REPO / s) for s in synth.CORE_SOURCES]
    simlib.run("lirs_core", sources, dict(MAX_W=MAX_W, MAX_H=MAX_H, MAX_RUNS=MAX_RUNS, N_LINES=N_LINES))
