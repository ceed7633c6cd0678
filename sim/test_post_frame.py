# SPDX-License-Identifier: Apache-2.0
"""post_frame, the post-frame stage: every word of every record against lirs.fixed.post.post_frame of
each part of lirs.fixed.parts.part_label.

The frames are FrameData of lirs.fixed.stream.FrameCtrl for drawn parts of every outcome (plates, blobs,
empty, too small, centrosymmetric, isotropic, no split, a full table) and frames of several parts
(lirs.fixed.cases.parts_frames) under random configurations; the bench writes each frame's runs into a
line-table model, shows the descriptor until the stage frees it, and takes the records with random
backpressure. Every wait is bounded by the frame's own latency bound. The REMC build gets a random
correction matrix per frame (the identity one in four).
"""

import math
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
from lirs.fixed import remc as fixed_remc
from lirs.fixed.cases import parts_frames, random_remc
from lirs.fixed.core import frame_beats
from lirs.fixed.layout import FLAGS
from lirs.fixed.params import Params
from lirs.fixed.parts import part_label
from lirs.fixed.post import post_frame, unpack
from lirs.fixed.stream import FrameCtrl
from lirs.program.build import program, step_bound
from lirs.program.machine import Machine, descriptor_fields

SOURCES = ["../sim/tb_post_frame.v", "post/post_frame.v", "post/post_seq.v", "post/table_walk.v",
           "post/part_label.v", "post/result_pack.v", "mult16.v", "sdp_ram.v", "lirs_check_params.v"]
KINDS = ["plate", "blob", "empty", "too_small", "centrosymmetric", "isotropic", "no_split", "table_full", "parts",
         "parts_full"]
OUTCOMES = ["empty", "too_small", "centrosymmetric", "isotropic", "no_split", "table_full", "parts_full"]
CLOCK_NS = 10
LABEL_CYCLES = 96                        # part_label: at most this per run of the table (sim/test_part_label.py)
MOMENT_CYCLES = 300                      # a moments pass: at most this per run of the table (sim/test_table_walk.py)
RUN_CYCLES = 60                          # a run pass: its start, the run's read and writes, its end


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
    elif kind == "parts_full":                           # lone pixels two apart: a part each
        img[::2, ::2] = 1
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
            "MIN_AREA": rng.choice([64, 0, rng.randrange(1 << 32)]), "REF_ANGLE": rng.randrange(1 << 24),
            "MIN_BLOB": rng.choice([0, 1, 16, rng.randrange(1 << 16)])}
    if kind == "too_small":
        regs["MIN_AREA"], regs["MIN_BLOB"] = rng.randrange(2, 1 << 32), 1
    if kind == "parts_full":
        regs["MIN_BLOB"] = 1
    if kind == "table_full":                             # specks aside, the noise is one part across the frame
        regs["MIN_BLOB"] = min(p.MAX_RUNS, 0xFFFF) // 2
    if kind == "no_split":
        regs["EQ_THR"] = (1 << 17) - 1                   # no line can give sides that unequal
    if kind in ("centrosymmetric", "no_split"):
        regs["CS_THR"] = 64225
    if kind == "isotropic":
        regs["ISO_THR"] = 1311
    if p.REMC:
        regs.update({"REMC_" + k: v for k, v in fixed_remc.IDENTITY.items()} if rng.randrange(4) == 0 else
                    random_remc(np.random.default_rng(rng.randrange(1 << 32)), min(p.MAX_W, 600), min(p.MAX_H, 600)))
    for name, value in regs.items():
        fc.write(name, value)


def parts_frame(rng, fc, p, size):
    """A FrameData of several parts (lirs.fixed.cases.parts_frames) in a frame of up to size x size."""
    fds = []
    for ev in parts_frames(rng.randrange(1 << 30), 1, p, max_size=min(p.MAX_W, p.MAX_H, size)):
        if ev[0] == "write":
            fc.write(*ev[1:])
        else:
            fds += fc.feed(*ev[1:])
    return fds[0]


def make_frame(rng, fc, p, kind, size):
    """One FrameData from the beats of a drawn frame at a random offset in a frame of up to size x size."""
    if kind == "parts":
        return parts_frame(rng, fc, p, max(size, 24))
    configure(rng, fc, p, kind)
    h, w = min(size, p.MAX_H), min(size, p.MAX_W)
    if kind == "table_full":                             # noise of 2 to 8 times the table's runs, frame-filling
        h, w = p.MAX_H, p.MAX_W
        while h * w // 16 > 2 * p.MAX_RUNS and min(h, w) >= 32:
            h, w = h // 2, w // 2
    elif kind == "parts_full":                           # more than MAX_PARTS lone pixels
        side = 2 * math.isqrt(p.MAX_PARTS) + 3
        h, w = min(side, p.MAX_H), min(side, p.MAX_W)
    else:
        h, w = rng.randint(max(1, h // 2), h), rng.randint(max(1, w // 2), w)
    part = np.zeros((h, w), bool)
    ph, pw = (h, w) if kind in ("table_full", "parts_full") else (rng.randint(max(1, h // 2), h),
                                                                  rng.randint(max(1, w // 2), w))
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
    """Descriptor to last record word, a bound from the frame: the labelling, and per record the
    instructions the program executes (each at most 12 cycles of overhead and 72 slots), the moments pass
    and the walks (each over the whole table), the REMC run passes (each read of a run and four writes;
    a pass over the part's runs reads the table once), the record's words with the sink's pauses."""
    records = len(machine.run_frame(fd, p))
    steps, machine.steps = machine.steps, 0
    passes = sum(e.startswith("walk") for e in machine.events)
    runs = machine.events.count("take_run")
    y = fd.runs[0][:p.MAX_RUNS]
    return (LABEL_CYCLES * len(y) + 16 + 84 * steps + passes * pass_bound(y) + RUN_CYCLES * runs
            + records * ((MOMENT_CYCLES + (p.N_LINES + 1) * p.REMC) * len(y) + 34 * 8 + 200))


def latency_bound(p, h=None, w=None):
    """cycle_bound of any frame of h lines of w pixels (default: any frame) at the parameters p: the
    labelling, then per record (at most MAX_PARTS) the moments pass, at most step_bound(N_LINES)
    instructions, a walk of the table per candidate line (at most N_LINES; at most MAX_RUNS runs, and
    ceil(w / 2) a line, on at most h rows), and the record's words. Loose: a frame's passes together
    read each of its runs at full cost only once per record of its part (README, make bench, measures)."""
    h, w = min(h or p.MAX_H, p.MAX_H), w or p.MAX_W
    runs = min(p.MAX_RUNS, h * ((w + 1) // 2))
    per_record = (MOMENT_CYCLES * runs + 84 * step_bound(p.N_LINES) + p.N_LINES * pass_cycles(runs, h)
                  + 34 * 8 + 200)
    if p.REMC:                             # its program, and a run pass per run for the moments and each line
        per_record += (84 * step_bound(p.N_LINES, runs) + (p.N_LINES + 1) * ((RUN_CYCLES + 1) * runs + RUN_CYCLES))
    return LABEL_CYCLES * runs + 16 + max(1, min(p.MAX_PARTS, runs)) * per_record


class RecordSink:
    """The record stream's consumer: wakes at tvalid, takes the words with random tready pauses."""

    def __init__(self, dut, rng, pause=0.4):
        self.dut, self.rng, self.pause = dut, rng, pause
        self.records = []
        self.cut = False                                     # a reset since the record's last word
        dut.m_axis_rec_tready.value = 0
        cocotb.start_soon(self.run())
        cocotb.start_soon(self.watch_reset())

    async def watch_reset(self):
        while True:
            await RisingEdge(self.dut.rst)
            self.cut = True

    async def run(self):
        dut, words = self.dut, []
        while True:
            if dut.m_axis_rec_tvalid.value != 1:
                await RisingEdge(dut.m_axis_rec_tvalid)
            await FallingEdge(dut.clk)
            dut.m_axis_rec_tready.value = int(self.rng.random() >= self.pause)
            await RisingEdge(dut.clk)
            if self.cut or dut.rst.value == 1:               # a record cut by a reset (even one that came
                words, self.cut = [], False                  #   while tvalid was low) is abandoned
            if dut.rst.value == 0 and dut.m_axis_rec_tready.value == 1 and dut.m_axis_rec_tvalid.value == 1:
                words.append(int(dut.m_axis_rec_tdata.value))
                if dut.m_axis_rec_tlast.value == 1:
                    self.records.append(words)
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
        self.machine = Machine(program(p.REMC))
        self.released = 0
        self.bound = 0                                   # of the frame submitted last
        self.records = []                                # (frame, expected record) in order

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
        y, a, b = (r[:p.MAX_RUNS] for r in fd.runs)
        full = len(fd.runs[0]) > p.MAX_RUNS
        await FallingEdge(dut.clk)
        dut.we_run.value = 1
        for i in range(len(y)):
            dut.wa_run.value = i
            dut.wd_run.value = (int(y[i]) << (2 * p.XW)) | (int(b[i]) << p.XW) | int(a[i])
            await FallingEdge(dut.clk)
        dut.we_run.value = 0
        fields = {name: v for name, v in descriptor_fields(fd, p).items()
                  if name not in ("n_lines", "cent_w") and not name.startswith("remc_")}
        fields.update(n_runs=len(y), y_f=int(fd.runs[0][p.MAX_RUNS]) if full else 0)
        dut.desc_remc.value = sum((fd.regs.get("REMC_" + k, v) & 0xFFFFFFFF) << (32 * i)
                                  for i, (k, v) in enumerate(fixed_remc.IDENTITY.items()))
        for name, value in fields.items():
            getattr(dut, f"desc_{name}").value = value
        dut.desc_valid.value = 1
        await with_timeout(RisingEdge(dut.desc_ready), self.bound * CLOCK_NS, "ns")
        await FallingEdge(dut.clk)
        dut.desc_valid.value = 0
        for name in fields:                        # once taken, the stream shows the next bank's descriptor
            sig = getattr(dut, f"desc_{name}")
            sig.value = self.rng.getrandbits(len(sig))

    async def check(self, fd):
        """Every record of the frame, in order, within the frame's bound from the first."""
        bound = cycle_bound(fd, self.p, self.machine)
        for pd in part_label(fd, self.p):
            expect = post_frame(pd, self.p)
            got = await self.sink.recv(bound)
            if got != expect.words:
                bad = {k: (v, expect.fields[k]) for k, v in unpack(got).items() if v != expect.fields[k]}
                raise AssertionError(f"frame {fd.frame_id}, part {pd.index}: fields (got, expected) {bad}")


def params():
    return Params(*(int(os.environ[f"PARAM_{k}"]) for k in ("MAX_W", "MAX_H", "MAX_RUNS", "N_LINES", "MAX_PARTS",
                                                           "REMC")))


def outcomes(fd, p):
    """The flags of OUTCOMES that the frame's records raise."""
    flags = 0
    for pd in part_label(fd, p):
        flags |= post_frame(pd, p).fields["flags"]
    return {name for name in OUTCOMES if flags >> FLAGS[name] & 1}


@cocotb.test()
async def records_match_model(dut):
    p = params()
    rng = random.Random(tb.seed(dut, "records_match_model"))
    bench = Bench(dut, p, rng)
    await bench.start()
    fc = FrameCtrl(p)
    # the largest set's full-table and too-many-parts frames take millions of cycles each
    count = 2 if simlib.level() == "quick" or p.MAX_RUNS * p.MAX_PARTS > 1 << 20 else 10
    kinds = [k for k in KINDS for _ in range(count)] + rng.choices(["plate", "blob"], k=4 * count)
    rng.shuffle(kinds)
    frames = [make_frame(rng, fc, p, kind, rng.choice([12, 40, 100, 600])) for kind in kinds]
    seen = set().union(*(outcomes(fd, p) for fd in frames))
    for kind in OUTCOMES:                  # a kind whose frames missed its outcome: more of them, bounded
        for _ in range(20):
            if kind in seen or (kind == "parts_full" and p.MAX_RUNS <= p.MAX_PARTS):
                break
            frames.append(make_frame(rng, fc, p, kind, rng.choice([12, 40, 100, 600])))
            seen |= outcomes(frames[-1], p)
    records = sum(len(part_label(fd, p)) for fd in frames)
    corrected = sum(post_frame(pd, p).inter.get("remc") is not None for fd in frames for pd in part_label(fd, p))
    dut._log.info(f"{len(frames)} frames, {records} records ({corrected} corrected), flags seen: {sorted(seen)}")
    assert corrected >= len(frames) // 3 if p.REMC else corrected == 0

    async def checker():
        for fd in frames:
            await bench.check(fd)

    task = cocotb.start_soon(checker())
    for k, fd in enumerate(frames):
        await bench.submit(fd, k)
    await task
    assert set(OUTCOMES) - ({"parts_full"} if p.MAX_RUNS <= p.MAX_PARTS else set()) <= seen
    assert records > len(frames) or p.MAX_PARTS == 1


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
    out = [(2048, 2048, 4096, 2, 16, 0), (64, 48, 200, 4, 3, 0), (256, 128, 1024, 1, 1, 0), (2048, 2048, 4096, 2, 16, 1)]
    return out + ([(4096, 4096, 65535, 8, 255, 0), (16, 16, 2, 3, 2, 0), (100, 37, 8, 8, 16, 0), (64, 48, 200, 4, 3, 1)]
                  if simlib.level() == "full" else [])


@pytest.mark.parametrize("max_w,max_h,max_runs,n_lines,max_parts,remc", configs())
def test_post_frame(max_w, max_h, max_runs, n_lines, max_parts, remc):
    simlib.run("tb_post_frame", SOURCES, {"MAX_W": max_w, "MAX_H": max_h, "MAX_RUNS": max_runs, "N_LINES": n_lines,
                                          "MAX_PARTS": max_parts, "REMC": remc}, test_module="test_post_frame")
