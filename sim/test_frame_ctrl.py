# SPDX-License-Identifier: Apache-2.0
"""frame_ctrl (with binarize) against the golden model.

The testbench drives the video port (random idle cycles) and the register inputs, plays line_table's
bank allocator (a bank is freed a random time after its descriptor slot was read, so SOF beats wait),
and rebuilds every frame from the events: its accepted part pixels must give the model's runs, its
stored line ends must be lines 0 .. H_f-1, and its slot must hold the model's frame id, stream flags,
W_f, H_f and latched registers. DROPPED and in_frame are checked after every beat segment.
"""

import cocotb
import numpy as np
import pytest
from cocotb.triggers import RisingEdge

import simlib
import stream_tb as tb
from lirs.fixed.layout import FLAGS

EVENTS = ("sof", "bank", "pix", "part", "x", "y", "eol", "cut", "cut_y", "close")
SLOT = ("frame_id", "flags", "width", "height")
STREAM_FLAGS = ("no_sof", "bad_line", "oversize", "truncated")


class Frame:
    def __init__(self, bank):
        self.bank = bank
        self.pixels = []             # accepted pixels (y, x, part) in stream order
        self.lines = []              # stored line ends, in order
        self.slot = None

    def runs(self):
        out = []
        for y, x, part in self.pixels:
            if part and out and out[-1][0] == y and out[-1][2] == x - 1:
                out[-1] = (y, out[-1][1], x)
            elif part:
                out.append((y, x, x))
        return out


class Side:
    """line_table's side of frame_ctrl: bank allocator, event sink, descriptor slot reader."""

    def __init__(self, dut, rng, hold):
        self.dut, self.rng, self.hold = dut, rng, hold
        self.ev = {n: getattr(dut, "ev_" + n) for n in EVENTS}
        self.done = []               # closed frames with their slot, in closing order
        self.reset()

    def reset(self):
        self.next_bank, self.busy, self.open, self.closed = 0, [False, False], {}, []
        self.reading, self.freeing = None, []
        self.dut.next_bank.value = 0
        self.dut.next_free.value = 1

    def idle(self):
        return not self.closed and self.reading is None

    async def run(self):
        dut = self.dut
        while True:
            await RisingEdge(dut.clk)
            if self.reading is not None:
                f = self.reading
                f.slot = {k: int(getattr(dut, "desc_" + k).value) for k in SLOT}
                self.done.append(f)
                self.freeing.append([f.bank, int(self.rng.integers(0, self.hold + 1))])
                self.reading = None
            self.events({n: int(s.value) for n, s in self.ev.items()})
            if dut.alloc.value:
                self.busy[self.next_bank] = True
                self.next_bank ^= 1
            for item in self.freeing:
                item[1] -= 1
                if item[1] < 0:
                    self.busy[item[0]] = False
            self.freeing = [item for item in self.freeing if item[1] >= 0]
            if self.closed:
                self.reading = self.closed.pop(0)
                dut.desc_sel.value = self.reading.bank
            dut.next_bank.value = self.next_bank
            dut.next_free.value = not self.busy[self.next_bank]

    def events(self, e):
        if e["cut"]:
            self.open[1 - e["bank"]].lines.append(e["cut_y"])
        if e["sof"]:
            self.open[e["bank"]] = Frame(e["bank"])
        if e["pix"]:
            self.open[e["bank"]].pixels.append((e["y"], e["x"], e["part"]))
        if e["eol"]:
            self.open[e["bank"]].lines.append(e["y"])
        for bank in sorted(range(2), key=lambda b: b == e["bank"]):      # the older frame first
            if e["close"] >> bank & 1:
                self.closed.append(self.open.pop(bank))


def check(frames, want):
    assert len(frames) == len(want), f"{len(frames)} frames closed, model closed {len(want)}"
    for i, (f, w) in enumerate(zip(frames, want)):
        exp = {k: w[k] for k in SLOT}
        exp["flags"] &= ~(1 << FLAGS["runs_full"])
        tb.compare(f.slot, exp, f"frame {i} slot")
        assert f.runs() == w["all_runs"], f"frame {i} runs: got {f.runs()} want {w['all_runs']}"
        assert f.lines == list(range(w["height"])), f"frame {i} line ends {f.lines}"
        xs = {}
        for y, x, _ in f.pixels:
            assert x == xs.get(y, -1) + 1, f"frame {i}: line {y} accepted pixels not x = 0, 1, ..."
            xs[y] = x


def bank_wait(hold):
    """Cycles a SOF may wait for a bank: the older frame's close event two cycles after its last beat,
    its slot read the cycle after, the bank freed hold cycles later, next_free the cycle after. Twice
    that, as margin."""
    return 2 * (2 + 1 + hold + 1 + 2)


async def settled(dut, side, model, hold):
    """Every frame closed so far handed over (at most one per bank is still to go)."""
    await tb.wait_for(dut, lambda: len(side.done) >= len(model.frames) and side.idle(), 2 * bank_wait(hold),
                      f"{len(model.frames)} frames")


async def run_scenario(dut, rng, plan, idle=0.3, hold=6, small=(40, 24), segs=(), model=None):
    """segs (play segments) first, then a video_scenario of plan; model: the golden model so far."""
    p = tb.params()
    model = model or tb.Model(p)
    side = Side(dut, rng, hold)
    task = cocotb.start_soon(side.run())
    video = tb.Video(dut, rng, idle, bank_wait(hold))

    async def settle():
        await settled(dut, side, model, hold)
        side.reset()

    await tb.play(dut, list(segs) + tb.video_scenario(rng, p, plan, small), video, model, settle)
    await settle()
    task.cancel()
    assert model.frames, "no frame closed"
    check(side.done, model.frames)
    assert video.bad_stalls == 0, "a beat other than a SOF was stalled"
    dut._log.info(f"{len(model.frames)} frames, {video.sof_stalls} SOF stall cycles")
    return model, video


async def start(dut):
    dut.s_axis_video_tvalid.value = 0
    dut.desc_sel.value = 0
    dut.next_free.value = 1
    dut.next_bank.value = 0
    await tb.start_clock(dut)


def seen_flags(model):
    return {name for name in FLAGS if any(w["flags"] >> FLAGS[name] & 1 for w in model.frames)}


@cocotb.test()
async def random_streams(dut):
    rng = tb.make_rng(dut, "random_streams")
    await start(dut)
    await run_scenario(dut, rng, tb.fault_plan(rng, 60 * tb.scale()))


@cocotb.test()
async def every_fault(dut):
    """Each fault several times; every stream flag must come up."""
    rng = tb.make_rng(dut, "every_fault")
    await start(dut)
    plan = [f for f in tb.FAULTS if f != "runs"] * 3 * tb.scale() + [None] * 10
    rng.shuffle(plan)
    model, _ = await run_scenario(dut, rng, plan)
    assert set(STREAM_FLAGS) <= seen_flags(model), seen_flags(model)


@cocotb.test()
async def back_to_back_tiny(dut):
    """1x1, 1xN and Nx1 frames without idle cycles; the allocator frees banks at once."""
    rng = tb.make_rng(dut, "back_to_back_tiny")
    await start(dut)
    await run_scenario(dut, rng, [None] * 150 * tb.scale(), idle=0.0, hold=0, small=(3, 3))


@cocotb.test()
async def sof_waits_for_bank(dut):
    """Banks held long: SOF beats wait, nothing else does, nothing is lost or repeated."""
    rng = tb.make_rng(dut, "sof_waits_for_bank")
    await start(dut)
    _, video = await run_scenario(dut, rng, [None] * 30 * tb.scale(), idle=0.0, hold=60, small=(4, 4))
    assert video.sof_stalls > 0


@cocotb.test()
async def frames_at_the_limits(dut):
    """The widest and the tallest frames the parameters allow (stream_tb.edge_segments)."""
    rng = tb.make_rng(dut, "frames_at_the_limits")
    p = tb.params()
    await start(dut)
    model, _ = await run_scenario(dut, rng, [None] * 4, segs=tb.edge_segments(rng, p))
    tb.check_edge_frames(model.frames, p)


@cocotb.test()
async def frame_id_wraps(dut):
    """The 16-bit frame id wraps from 0xFFFF to 0: one-beat frames up to shortly before the wrap, then
    random frames (every fault but reset) across it, each slot against the model."""
    rng = tb.make_rng(dut, "frame_id_wraps")
    p = tb.params()
    await start(dut)
    model = tb.Model(p)
    model.write({"FRAME_H": 1})
    tb.drive_regs(dut, model.ctrl.regs)
    # n one-beat frames, one a clock: next_free stays high, so no SOF waits and n clocks take n beats;
    # one bank will do, the id counter does not depend on it
    n = 0x10000 - 12
    await tb.hold_beat(dut, n, 255, 1, 1)
    await tb.cycles(dut, 4)
    assert int(dut.desc_frame_id.value) == n - 1, f"frame id {int(dut.desc_frame_id.value)} after {n} frames"
    assert int(dut.dropped.value) == 0 and not dut.in_frame.value
    # fewer than 2^16 frames so far, so the model's next id is n (feeding it the n frames takes 13 s)
    model.ctrl.frame_id = n
    plan = tb.fault_plan(rng, 24, [f for f in tb.FAULTS if f != "reset"], rate=0.3)
    model, _ = await run_scenario(dut, rng, plan, model=model)
    ids = [w["frame_id"] for w in model.frames]
    assert ids[0] == n and 0xFFFF in ids and ids[ids.index(0xFFFF) + 1] == 0, ids


@cocotb.test(skip=simlib.level() != "full")
async def saturated_lengths(dut):
    """Lines of 65535 beats and more: lengths saturate at 65535, so 65536 and 65535 beats are equal."""
    rng = tb.make_rng(dut, "saturated_lengths")
    await start(dut)
    model = tb.Model(tb.params())
    tb.drive_regs(dut, model.ctrl.regs)
    side = Side(dut, rng, 0)
    task = cocotb.start_soon(side.run())
    video = tb.Video(dut, rng, 0.0, bank_wait(0))
    for lens in ([65536, 65535], [65535, 65534]):
        data, user, last = tb.frame_beats([rng.integers(0, 256, n, dtype=np.uint8) for n in lens])
        await video.send(data, user, last)
        model.feed(data, user, last)
    end = (np.zeros(1, np.uint8), np.ones(1, bool), np.zeros(1, bool))
    await video.send(*end)
    model.feed(*end)
    await settled(dut, side, model, 0)
    task.cancel()
    check(side.done, model.frames)
    assert [bool(w["flags"] >> FLAGS["bad_line"] & 1) for w in model.frames] == [False, True]


PARAMS = [(16, 16), (64, 48), (2048, 2048)] + ([(4096, 4096), (100, 16)] if simlib.level() == "full" else [])


@pytest.mark.parametrize("max_w,max_h", PARAMS)
def test_frame_ctrl(max_w, max_h):
    simlib.run("frame_ctrl", ["frame_ctrl.v"], {"MAX_W": max_w, "MAX_H": max_h}, test_module="test_frame_ctrl")
