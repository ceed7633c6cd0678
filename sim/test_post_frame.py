# SPDX-License-Identifier: Apache-2.0
"""post_frame, the post-frame stage: every word of each record against lirs.fixed.post.post_frame.

The frames are FrameData of lirs.fixed.stream.FrameCtrl for drawn parts of every outcome (plates, blobs,
empty, too small, centrosymmetric, isotropic, no split, a full table) under random configurations; the
bench writes each frame's runs into a line-table model, shows the descriptor until the stage frees it,
and takes the records with random backpressure. Every wait is bounded by the frame's own latency bound.
"""

import os
import random

import cocotb
import cv2
import numpy as np
import pytest
from cocotb.clock import Clock
from cocotb.triggers import FallingEdge, RisingEdge, Timer, with_timeout

import simlib
import stream_tb as tb
from lirs.fixed.core import frame_beats
from lirs.fixed.params import Params
from lirs.fixed.post import post_frame, unpack
from lirs.fixed.stream import FrameCtrl
from lirs.program.build import program, step_bound
from lirs.program.machine import Machine, descriptor_fields
from lirs.program.ports import MOMENTS

SOURCES = ["../sim/tb_post_frame.v", "post/post_frame.v", "post/post_seq.v", "post/table_walk.v",
           "post/result_pack.v", "mult16.v", "sdp_ram.v", "lirs_check_params.v"]
KINDS = ["plate", "blob", "empty", "too_small", "centrosymmetric", "isotropic", "no_split", "table_full"]
CLOCK_NS = 10


def draw(rng, kind, h, w):
    """A binary image of the given kind (True = part)."""
    img = np.zeros((h, w), np.uint8)
    cx, cy = w // 2, h // 2
    if kind == "too_small":
        img[rng.randrange(h), rng.randrange(w)] = 1
    elif kind == "centrosymmetric":                      # a filled rectangle centred on a pixel
        a, b = rng.randrange(1, max(2, w // 3)), rng.randrange(1, max(2, h // 3))
        img[cy - b:cy + b + 1, cx - a:cx + a + 1] = 1
    elif kind == "isotropic":
        cv2.circle(img, (cx, cy), max(1, min(h, w) // 3), 1, -1)
    elif kind == "table_full":
        img = (np.random.default_rng(rng.randrange(1 << 32)).random((h, w)) < 0.5).astype(np.uint8)
    elif kind == "blob":
        for _ in range(rng.randrange(1, 4)):
            y0, x0 = rng.randrange(h), rng.randrange(w)
            y1, x1 = rng.randrange(y0, h) + 1, rng.randrange(x0, w) + 1
            noise = np.random.default_rng(rng.randrange(1 << 32)).random((y1 - y0, x1 - x0))
            img[y0:y1, x0:x1] |= (noise < rng.uniform(0.4, 0.95)).astype(np.uint8)
    elif kind == "plate":                                # rotated ellipse with holes
        cv2.ellipse(img, (cx + rng.randint(-2, 2), cy + rng.randint(-2, 2)),
                    (rng.randrange(2, max(3, w // 2 - 1)), rng.randrange(2, max(3, h // 2 - 1))),
                    rng.uniform(0, 180), 0, 360, 1, -1)
        for _ in range(rng.randrange(4)):
            cv2.circle(img, (rng.randrange(w), rng.randrange(h)), rng.randrange(1, max(2, w // 8)), 0, -1)
    return img.astype(bool)


def configure(rng, fc, p, kind):
    regs = {"CTRL": rng.randrange(2), "THRESHOLD": rng.randrange(1, 256),
            "ALPHA": rng.choice([0x400000, 0x200000, rng.randrange(1 << 24)]),
            "ITER_LIMIT": rng.randrange(p.N_LINES + 3),
            "EQ_THR": rng.choice([655, rng.randrange(1 << 12), rng.randrange(1 << 17)]),
            "CS_THR": rng.choice([64225, rng.randrange(1 << 17)]),
            "ISO_THR": rng.choice([1311, rng.randrange(1 << 14)]),
            "MIN_AREA": rng.choice([64, 0, rng.randrange(1 << 32)]), "REF_ANGLE": rng.randrange(1 << 24)}
    if kind == "too_small":
        regs["MIN_AREA"] = rng.randrange(2, 1 << 32)
    if kind == "no_split":
        regs["EQ_THR"] = (1 << 17) - 1                   # no line can give sides that unequal
    if kind in ("centrosymmetric", "no_split"):
        regs["CS_THR"] = 64225
    if kind == "isotropic":
        regs["ISO_THR"] = 1311
    for name, value in regs.items():
        fc.write(name, value)


def make_frame(rng, fc, p, kind, size):
    """One FrameData from the beats of a drawn frame at a random offset in a frame of up to size x size."""
    configure(rng, fc, p, kind)
    h, w = min(size, p.MAX_H), min(size, p.MAX_W)
    if kind == "table_full":                             # noise of 2 to 8 times the table's runs, frame-filling
        h, w = p.MAX_H, p.MAX_W
        while h * w // 16 > 2 * p.MAX_RUNS and min(h, w) >= 32:
            h, w = h // 2, w // 2
    else:
        h, w = rng.randint(max(1, h // 2), h), rng.randint(max(1, w // 2), w)
    part = np.zeros((h, w), bool)
    ph, pw = (h, w) if kind == "table_full" else (rng.randint(max(1, h // 2), h), rng.randint(max(1, w // 2), w))
    oy, ox = rng.randrange(h - ph + 1), rng.randrange(w - pw + 1)
    part[oy:oy + ph, ox:ox + pw] = draw(rng, "blob" if kind == "no_split" else kind, ph, pw)
    thr = fc.regs["THRESHOLD"]
    on, off = (thr, thr - 1) if not fc.regs["CTRL"] else (thr - 1, thr)
    img = np.where(part, on, off).astype(np.uint8)
    fc.write("FRAME_H", img.shape[0])
    (fd,) = fc.feed(*frame_beats(img))
    if rng.randrange(4) == 0:
        fd.flags |= set(rng.sample(["bad_line", "no_sof", "oversize", "truncated"], rng.randrange(1, 3)))
    return fd


def pass_cycles(runs, rows):
    """Cycles of one pass over `runs` runs on `rows` rows: per A run its read, split and six sums, per B
    run its read and a sum, per row the DDA's three operations, each at most its limbs and the
    pipeline's depth."""
    return 80 * runs + 30 * rows + 200


def pass_bound(y):
    """pass_cycles of the runs of rows y."""
    return pass_cycles(len(y), int(y.max() - y.min()) + 1 if len(y) else 0)


def cycle_bound(fd, p, machine):
    """Descriptor to last record word, a bound from the frame: the instructions the program executes
    (each at most 12 cycles of overhead and 72 slots), the table passes, the record's words with the
    sink's pauses."""
    machine.run_frame(fd, p)
    steps, machine.steps = machine.steps, 0
    passes = sum(e.startswith("walk") for e in machine.events)
    return 84 * steps + passes * pass_bound(fd.table(p.MAX_RUNS)[0]) + 34 * 8 + 100


def latency_bound(p, h=None, w=None):
    """cycle_bound of any frame of h lines of w pixels (default: any frame) at the parameters p: the
    program executes at most step_bound(N_LINES) instructions and walks the table once per candidate line (at most N_LINES; at most MAX_RUNS runs, and
    ceil(w / 2) a line, on at most h rows), then sends the record. For the defaults (2048, 2048, 4096,
    2): 1.22 M cycles; the measured worst case is 285 926 (README, make bench)."""
    h, w = min(h or p.MAX_H, p.MAX_H), w or p.MAX_W
    runs = min(p.MAX_RUNS, h * ((w + 1) // 2))
    return 84 * step_bound(p.N_LINES) + p.N_LINES * pass_cycles(runs, h) + 34 * 8 + 100


class RecordSink:
    """The record stream's consumer: wakes at tvalid, takes the words with random tready pauses."""

    def __init__(self, dut, rng, pause=0.4):
        self.dut, self.rng, self.pause = dut, rng, pause
        self.records = []
        dut.m_axis_rec_tready.value = 0
        cocotb.start_soon(self.run())

    async def run(self):
        dut, words = self.dut, []
        while True:
            if dut.m_axis_rec_tvalid.value != 1:
                await RisingEdge(dut.m_axis_rec_tvalid)
            await FallingEdge(dut.clk)
            dut.m_axis_rec_tready.value = int(self.rng.random() >= self.pause)
            await RisingEdge(dut.clk)
            if dut.m_axis_rec_tready.value == 1 and dut.m_axis_rec_tvalid.value == 1:
                words.append(int(dut.m_axis_rec_tdata.value))
                if dut.m_axis_rec_tlast.value == 1:
                    self.records.append(words)
                    words = []
            if dut.rst.value == 1:                           # a record cut by a reset is abandoned
                words = []

    async def recv(self, cycles):
        for _ in range(cycles // 64 + 1):
            if self.records:
                return self.records.pop(0)
            await Timer(64 * CLOCK_NS, "ns")
        raise AssertionError(f"no record within {cycles} cycles")


class Bench:
    def __init__(self, dut, p, rng, pause=0.4):
        self.dut, self.p, self.rng = dut, p, rng
        self.sink = RecordSink(dut, rng, pause)
        self.machine = Machine(program())
        self.released = 0
        self.bound = 0                                   # of the frame submitted last

    async def start(self):
        Clock(self.dut.clk, CLOCK_NS, unit="ns").start()
        self.dut.we_run.value = 0
        self.dut.desc_valid.value = 0
        await self.reset()
        cocotb.start_soon(self.count_releases())

    async def reset(self, cycles=2):
        self.dut.rst.value = 1
        for _ in range(cycles):
            await RisingEdge(self.dut.clk)
        self.dut.rst.value = 0

    async def count_releases(self):
        while True:
            await RisingEdge(self.dut.rd_release)
            self.released += 1

    async def until(self, cond, cycles, what):
        for _ in range(cycles // 64 + 1):
            if cond():
                return
            await Timer(64 * CLOCK_NS, "ns")
        raise AssertionError(f"{what} within {cycles} cycles")

    async def submit(self, fd, submitted):
        """Fill the table once the previous frame released it, then show the descriptor until it is freed."""
        p, dut = self.p, self.dut
        await self.until(lambda: self.released >= submitted, self.bound, "the previous frame released no table")
        self.bound = cycle_bound(fd, p, self.machine)
        assert self.bound <= latency_bound(p, fd.height, fd.width), f"frame {fd.frame_id}: above latency_bound"
        y, a, b = fd.table(p.MAX_RUNS)
        await FallingEdge(dut.clk)
        dut.we_run.value = 1
        for i in range(len(y)):
            dut.wa_run.value = i
            dut.wd_run.value = (int(y[i]) << (2 * p.XW)) | (int(b[i]) << p.XW) | int(a[i])
            await FallingEdge(dut.clk)
        dut.we_run.value = 0
        fields = descriptor_fields(fd, p)
        for name, value in fields.items():
            if name != "n_lines" and name not in MOMENTS:
                getattr(dut, f"desc_{name}").value = value
        dut.desc_moments.value = tb.moments_vector(fields, p)
        dut.desc_valid.value = 1
        await with_timeout(RisingEdge(dut.desc_ready), self.bound * CLOCK_NS, "ns")
        await FallingEdge(dut.clk)
        dut.desc_valid.value = 0
        for name in descriptor_fields(fd, p):      # once taken, the stream shows the next bank's descriptor
            if name != "n_lines" and name not in MOMENTS:
                sig = getattr(dut, f"desc_{name}")
                sig.value = self.rng.getrandbits(len(sig))
        dut.desc_moments.value = self.rng.getrandbits(len(dut.desc_moments))

    async def check(self, fd):
        expect = post_frame(fd, self.p)
        got = await self.sink.recv(cycle_bound(fd, self.p, self.machine))
        if got != expect.words:
            bad = {k: (v, expect.fields[k]) for k, v in unpack(got).items() if v != expect.fields[k]}
            raise AssertionError(f"frame {fd.frame_id}: fields (got, expected) {bad}")


def params():
    return Params(*(int(os.environ[f"PARAM_{k}"]) for k in ("MAX_W", "MAX_H", "MAX_RUNS", "N_LINES")))


@cocotb.test()
async def records_match_model(dut):
    p = params()
    rng = random.Random(tb.seed(dut, "records_match_model"))
    bench = Bench(dut, p, rng)
    await bench.start()
    fc = FrameCtrl(p)
    count = 2 if simlib.level() == "quick" else 25
    kinds = [k for k in KINDS for _ in range(count)] + rng.choices(["plate", "blob"], k=4 * count)
    rng.shuffle(kinds)
    frames = [make_frame(rng, fc, p, kind, rng.choice([12, 40, 100, 600])) for kind in kinds]
    seen = {name for fd in frames for name in ("empty", "too_small", "centrosymmetric", "isotropic", "no_split",
                                               "table_full") if post_frame(fd, p).fields["flags"] >> _bit(name) & 1}
    dut._log.info(f"{len(frames)} frames, flags seen: {sorted(seen)}")

    async def checker():
        for fd in frames:
            await bench.check(fd)

    task = cocotb.start_soon(checker())
    for k, fd in enumerate(frames):
        await bench.submit(fd, k)
    await task
    assert {"empty", "too_small", "centrosymmetric", "isotropic", "no_split", "table_full"} <= seen


def _bit(name):
    from lirs.fixed.layout import FLAGS
    return FLAGS[name]


@cocotb.test()
async def reset_recovers(dut):
    """A reset at a random point of a frame's post-frame work abandons the record unless it was complete
    before the reset; the frames after the reset are exact."""
    p = params()
    rng = random.Random(tb.seed(dut, "reset_recovers"))
    bench = Bench(dut, p, rng)
    await bench.start()
    fc = FrameCtrl(p)
    for _ in range(3):
        fd = make_frame(rng, fc, p, rng.choice(["plate", "blob"]), 40)
        await bench.submit(fd, bench.released)
        await Timer(rng.randrange(1, cycle_bound(fd, p, bench.machine)) * CLOCK_NS, "ns")
        await RisingEdge(dut.clk)
        await bench.reset(1)
        bench.sink.records.clear()                       # whether the record was complete or not
        bench.released = 0
        fd = make_frame(rng, fc, p, rng.choice(["plate", "blob"]), 40)
        await bench.submit(fd, 0)
        await bench.check(fd)


def configs():
    out = [(2048, 2048, 4096, 2), (64, 48, 200, 4), (256, 128, 1024, 1)]
    return out + ([(4096, 4096, 65535, 8), (16, 16, 2, 3), (100, 37, 8, 8)] if simlib.level() == "full" else [])


@pytest.mark.parametrize("max_w,max_h,max_runs,n_lines", configs())
def test_post_frame(max_w, max_h, max_runs, n_lines):
    simlib.run("tb_post_frame", SOURCES, {"MAX_W": max_w, "MAX_H": max_h, "MAX_RUNS": max_runs, "N_LINES": n_lines},
               test_module="test_post_frame")
