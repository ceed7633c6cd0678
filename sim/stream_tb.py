# SPDX-License-Identifier: Apache-2.0
"""Testbench parts shared by the streaming-stage tests (frame_ctrl, line_table, lirs_stream).

Everything expected comes from the golden model (lirs.fixed.stream.FrameCtrl / FrameData); this module
only makes stimulus, drives ports and turns FrameData into the values the hardware must hand over.
Each test of every bench in sim/ seeds its generator with seed() and logs it: LIRS_SEED=<seed> replays it.
Every wait for the DUT is bounded by a number of cycles derived from the parameters (a hang fails).
"""

import os

import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import FallingEdge, RisingEdge, Timer

import simlib
from lirs.fixed.cases import random_part
from lirs.fixed.layout import FLAGS
from lirs.fixed.params import Params
from lirs.fixed.stream import FrameCtrl
from lirs.program.ports import PAGED

POST_REGS = PAGED                                   # lirs_regs pages them
STREAM_REGS = ("CTRL", "THRESHOLD", "FRAME_H")     # frame_ctrl's inputs
REG_WIDTHS = {"CTRL": 1, "THRESHOLD": 8, "FRAME_H": 16, "ALPHA": 24, "ITER_LIMIT": 8, "EQ_THR": 17,
              "CS_THR": 17, "ISO_THR": 17, "MIN_AREA": 32, "REF_ANGLE": 24, "MIN_BLOB": 16}


def params():
    """The parameters the DUT was built with (simlib passes them as PARAM_<name>)."""
    names = ("MAX_W", "MAX_H", "MAX_RUNS")
    return Params(**{k: int(os.environ[f"PARAM_{k}"]) for k in names if f"PARAM_{k}" in os.environ})


def scale():
    """Work multiplier: 1 for quick (make test), 4 for full (make sim, which CI runs after make test)."""
    return 1 if simlib.level() == "quick" else 4


CLK_NS = 10
IDLE_RUN = 64                        # random idle cycles in a row (idle <= 0.4): P(64 of them) < 1e-25


def seed(dut, name):
    """The test's seed: LIRS_SEED if set, else fresh entropy; logged so that the run can be replayed."""
    value = int(os.environ.get("LIRS_SEED") or np.random.SeedSequence().entropy % (1 << 32))
    dut._log.info(f"{name}: seed {value} (replay with LIRS_SEED={value})")
    return value


def make_rng(dut, name):
    return np.random.default_rng(seed(dut, name))


def accept_wait(ready):
    """Cycles PostSide may leave a descriptor waiting at desc_ready probability `ready`:
    P(no accept in 40 / ready cycles) < e^-40."""
    return int(40 / ready) + 1


def bank_wait(p, ready, hold):
    """Cycles a SOF may wait for a bank while PostSide holds both: the older frame's descriptor comes
    four cycles after its close, it is accepted (accept_wait), its n_runs <= MAX_RUNS runs are read (two
    cycles of read latency), it is held (hold) and released. Twice that, as margin."""
    return 2 * (4 + accept_wait(ready) + p.MAX_RUNS + 2 + hold + 2)


async def wait_for(dut, cond, limit, what):
    """Wait until cond() holds, checked every clock; fail after limit cycles."""
    for _ in range(limit):
        if cond():
            return
        await RisingEdge(dut.clk)
    assert cond(), f"{what}: not within {limit} cycles"


async def start_clock(dut, reset_cycles=3):
    Clock(dut.clk, CLK_NS, unit="ns").start()
    await reset(dut, reset_cycles)


async def reset(dut, cycles=3):
    dut.rst.value = 1
    for _ in range(cycles):
        await RisingEdge(dut.clk)
    dut.rst.value = 0


async def cycles(dut, n):
    for _ in range(n):
        await RisingEdge(dut.clk)


async def hold_beat(dut, n, data, user, last):
    """One beat held valid on the video port for n clocks: n beats where tready stays high, and one
    timer instead of n clock waits (the long tests' frames)."""
    await FallingEdge(dut.clk)
    dut.s_axis_video_tdata.value, dut.s_axis_video_tuser.value = data, user
    dut.s_axis_video_tlast.value, dut.s_axis_video_tvalid.value = last, 1
    await Timer(n * CLK_NS, "ns")
    dut.s_axis_video_tvalid.value = 0


# ---------------------------------------------------------------------------------------------
# Stimulus

def picture(rng, h, w, thr, pol):
    """A binary-ish frame: a shape, noise, stripes, empty or full, grey values close to THRESHOLD."""
    kind = rng.choice(["blob", "blob", "noise", "stripes", "empty", "full"])
    yy, xx = np.mgrid[:h, :w]
    if kind == "blob":
        cy, cx = rng.uniform(-0.2, 1.2, 2) * (h, w)
        ry, rx = rng.uniform(0.1, 0.8, 2) * (h, w) + 0.5
        t = rng.uniform(0, np.pi)
        u = ((xx - cx) * np.cos(t) + (yy - cy) * np.sin(t)) / rx
        v = ((yy - cy) * np.cos(t) - (xx - cx) * np.sin(t)) / ry
        mask = (u * u + v * v <= 1) ^ (rng.random((h, w)) < 0.03)
    elif kind == "noise":
        mask = rng.random((h, w)) < rng.uniform(0.1, 0.9)
    elif kind == "stripes":
        mask = (xx % rng.integers(2, 5)) == 0
    else:
        mask = np.full((h, w), kind == "full")
    return grey(rng, mask ^ bool(pol), thr)


def grey(rng, bright, thr):
    """Grey values: >= thr where bright, < thr elsewhere, mostly within a few levels of thr."""
    step = rng.geometric(0.3, bright.shape) - 1
    hi = np.minimum(255, thr + step)
    lo = np.maximum(0, thr - 1 - step) if thr > 0 else hi
    return np.where(bright, hi, lo).astype(np.uint8)


def frame_beats(lines, cut=False):
    """Beats (data, user, last) of one frame: SOF on the first beat, EOL ending each line except a
    cut last line."""
    data = np.concatenate(lines).astype(np.uint8)
    user = np.zeros(len(data), bool)
    user[0] = True
    last = np.zeros(len(data), bool)
    last[np.cumsum([len(line) for line in lines]) - 1] = True
    if cut:
        last[-1] = False
    return data, user, last


def junk(rng, n):
    """Beats without SOF (dropped outside a frame)."""
    return (rng.integers(0, 256, n).astype(np.uint8), np.zeros(n, bool), rng.random(n) < 0.2)


def placed_part(rng, h, w, ph, pw, corner):
    """An h x w mask holding one part of at most ph x pw (cases.random_part, or noise if that is thin),
    cut to its bounding box and put into the far corner (touching x = w - 1 and y = h - 1) or at a
    random offset in the far half of the frame."""
    part = random_part(rng, pw, ph) if min(ph, pw) >= 4 else rng.random((ph, pw)) < 0.5
    ys, xs = np.nonzero(part)
    part = part[ys.min():ys.max() + 1, xs.min():xs.max() + 1] if len(ys) else np.ones((1, 1), bool)
    bh, bw = part.shape
    if corner:
        oy, ox = h - bh, w - bw
    else:
        oy, ox = (int(rng.integers((n - b) // 2, n - b + 1)) for n, b in ((h, bh), (w, bw)))
    mask = np.zeros((h, w), bool)
    mask[oy:oy + bh, ox:ox + bw] = part
    return mask


def edge_masks(rng, p, budget=8192):
    """Part masks of frames at the parameters' limits, about `budget` pixels at most: the widest frame
    (MAX_W x MAX_H, or MAX_W wide with as many lines as the budget allows) with its part in the far
    corner and again at a far offset, and the tallest (MAX_H lines, as narrow as the budget needs)
    with its part in the far corner."""
    wide = (min(p.MAX_H, max(1, budget // p.MAX_W)), p.MAX_W)
    tall = (p.MAX_H, min(p.MAX_W, max(1, budget // p.MAX_H)))
    out = []
    for (h, w), corner in ((wide, True), (wide, False), (tall, True)):
        ph, pw = (int(rng.integers(max(1, n // 4), max(1, n // 2) + 1)) for n in (h, w))
        out.append(placed_part(rng, h, w, ph, pw, corner))
    return out


def edge_segments(rng, p):
    """play segments of edge_masks' frames under random registers (THRESHOLD >= 1: at 0 every pixel
    would be part)."""
    segs = []
    for mask in edge_masks(rng, p):
        regs = random_regs(rng, mask.shape[0])
        regs["THRESHOLD"] = max(1, regs["THRESHOLD"])
        pic = grey(rng, mask ^ bool(regs["CTRL"]), regs["THRESHOLD"])
        segs += [("regs", regs), ("beats",) + frame_beats(list(pic))]
    return segs


def check_edge_frames(frames, p):
    """The first three frames are edge_masks' (parts in the far corner and far from the origin): each
    reached the largest coordinates its size allows."""
    def far(f):                      # the largest x and y of the frame's runs
        return max(xb for _, _, xb in f["all_runs"]), max(y for y, _, _ in f["all_runs"])

    wide, _, tall = frames[:3]
    assert (wide["width"], *far(wide)) == (p.MAX_W, p.MAX_W - 1, wide["height"] - 1), wide
    assert (tall["height"], *far(tall)[::-1]) == (p.MAX_H, p.MAX_H - 1, tall["width"] - 1), tall


def random_regs(rng, frame_h):
    regs = {name: int(rng.integers(0, 1 << REG_WIDTHS[name])) for name in POST_REGS}
    thr = int(rng.choice([0, 1, 254, 255, int(rng.integers(0, 256))], p=[0.05, 0.05, 0.05, 0.05, 0.8]))
    regs.update(CTRL=int(rng.integers(0, 2)), THRESHOLD=thr, FRAME_H=frame_h)
    return regs


FAULTS = ("short", "long", "cut", "truncated", "extra", "junk", "wide", "tall", "runs", "reset", "split")


def fault_plan(rng, n_frames, faults=FAULTS, rate=0.5):
    """A random fault (or None) per frame."""
    return [str(rng.choice(faults)) if rng.random() < rate else None for _ in range(n_frames)]


def video_scenario(rng, p, plan, small=(40, 24)):
    """Segments ('regs', dict) | ('beats', data, user, last) | ('reset',): one frame of random size
    (at most `small` unless the fault needs more) and content per entry of plan, a fault or None:
      short/long   a later line shorter/longer than line 0 (bad_line; long beyond MAX_W: oversize)
      cut          the last line is cut by the next SOF (bad_line; also 30 % of short/long/wide/tall)
      truncated    FRAME_H beyond the frame's lines: the next SOF closes it (truncated)
      extra        FRAME_H below the frame's lines: the rest is dropped (no_sof on the next frame)
      junk         beats without SOF before the frame (no_sof)
      wide/tall    wider than MAX_W / taller than MAX_H (oversize)
      runs         more runs than MAX_RUNS (runs_full)
      reset        reset after a random part of the frame (the frame never closes)
      split        registers rewritten in the middle of the frame (they only apply to the next one)
    The scenario ends with a lone SOF beat, which closes the last frame when FRAME_H = 0."""
    segs = []
    sw, sh = min(p.MAX_W, small[0]), min(p.MAX_H, small[1])
    if rng.random() < 0.3:
        segs.append(("beats",) + junk(rng, int(rng.integers(1, 6))))
    for fault in plan:
        w = int(rng.choice([1, 2, rng.integers(1, sw + 1), rng.integers(1, sw + 1)]))
        h = int(rng.choice([1, 2, rng.integers(1, sh + 1), rng.integers(1, sh + 1)]))
        if fault == "wide":
            w, h = p.MAX_W + int(rng.integers(1, 4)), min(h, 3)
        elif fault == "tall":
            w, h = min(w, 3), p.MAX_H + int(rng.integers(1, 4))
        elif fault == "runs":
            w = min(p.MAX_W, 2 * int(np.sqrt(p.MAX_RUNS)) + 2)
            h = min(p.MAX_H + 1, p.MAX_RUNS // ((w + 1) // 2) + 2)
        elif fault in ("short", "long", "extra"):
            h = max(h, 2)
        regs = random_regs(rng, int(rng.choice([0, h])))
        if fault == "runs":
            regs["THRESHOLD"] = max(1, regs["THRESHOLD"])      # stripes need grey values below it
        if fault == "truncated":
            regs["FRAME_H"] = h + int(rng.integers(1, 3))
        elif fault == "extra":
            regs["FRAME_H"] = int(rng.integers(1, h))
        pic = picture(rng, h, w, regs["THRESHOLD"], regs["CTRL"])
        if fault == "runs":
            stripes = np.broadcast_to(np.arange(w) % 2 == 0, (h, w))
            pic = grey(rng, stripes ^ bool(regs["CTRL"]), regs["THRESHOLD"])
        lines = list(pic)
        if fault == "short" and w > 1:
            y = int(rng.integers(1, h))
            lines[y] = lines[y][:int(rng.integers(1, w))]
        elif fault == "long":
            y = int(rng.integers(1, h))
            lines[y] = np.concatenate([lines[y], rng.integers(0, 256, int(rng.integers(1, 4)), np.uint8)])
        cut = fault == "cut" or (fault in ("short", "long", "wide", "tall") and rng.random() < 0.3)
        if cut:
            lines[-1] = lines[-1][:int(rng.integers(1, w + 1))]
        if fault == "junk":
            segs.append(("beats",) + junk(rng, int(rng.integers(1, 6))))
        segs.append(("regs", regs))
        data, user, last = frame_beats(lines, cut)
        if fault in ("reset", "split"):
            k = int(rng.integers(1, len(data) + 1))
            segs.append(("beats", data[:k], user[:k], last[:k]))
            if fault == "reset":
                segs.append(("reset",))
                segs.append(("beats",) + junk(rng, int(rng.integers(1, 4))))
                continue
            segs.append(("regs", random_regs(rng, int(rng.choice([0, h])))))
            data, user, last = data[k:], user[k:], last[k:]
        if len(data):
            segs.append(("beats", data, user, last))
    segs.append(("beats", np.zeros(1, np.uint8), np.ones(1, bool), np.zeros(1, bool)))
    return segs


# ---------------------------------------------------------------------------------------------
# Golden model: what a FrameData obliges the streaming stage to hand over

def expect(fd, p):
    y, a, b = fd.runs
    ty, ta, tb = (r[:p.MAX_RUNS] for r in fd.runs)
    full = len(y) > p.MAX_RUNS
    flags = set(fd.flags) | ({"runs_full"} if full else set())
    e = dict(frame_id=fd.frame_id, flags=sum(1 << FLAGS[f] for f in flags), width=fd.width,
             height=fd.height, n_runs=len(ty), y_f=int(y[p.MAX_RUNS]) if full else 0)
    e.update({name.lower(): fd.regs[name] for name in POST_REGS})
    e["runs"] = list(zip(ty.tolist(), ta.tolist(), tb.tolist()))
    e["all_runs"] = list(zip(y.tolist(), a.tolist(), b.tolist()))
    return e


def compare(got, want, what):
    """Assert every key of got equals want; name the first mismatches."""
    bad = [f"{k}: got {got[k]} want {want[k]}" for k in got if got[k] != want[k]]
    assert not bad, f"{what}: " + "; ".join(bad[:6])


class Model:
    """The golden model fed with the same register writes, beats and resets as the DUT."""

    def __init__(self, p):
        self.p = p
        self.ctrl = FrameCtrl(p)
        self.frames = []             # expect() of every frame closed so far, in order

    def write(self, regs):
        for name, value in regs.items():
            self.ctrl.write(name, value)

    def feed(self, data, user, last):
        self.frames += [expect(fd, self.p) for fd in self.ctrl.feed(data, user, last)]

    def reset(self, regs):
        """A reset abandons the open frame; the register file is driven separately, so it keeps regs."""
        self.ctrl.reset()
        self.write(regs)


def drive_regs(dut, regs):
    for name, value in regs.items():
        if name in STREAM_REGS:
            getattr(dut, "cfg_" + name.lower()).value = value


async def check_counters(dut, model):
    """DROPPED and in_frame, once the last beat has gone through frame_ctrl's two stages."""
    await cycles(dut, 3)
    assert int(dut.dropped.value) == model.ctrl.dropped, "DROPPED"
    assert int(dut.in_frame.value) == (model.ctrl.frame is not None), "in_frame"


async def play(dut, segs, video, model, settle):
    """Apply video_scenario segments to the DUT (cfg inputs, beats, reset) and to the model.
    settle() runs before a reset: it waits until every frame closed so far has been handed over.
    DROPPED and in_frame are compared after each segment of beats."""
    regs = dict(model.ctrl.regs)
    drive_regs(dut, regs)
    for seg in segs:
        if seg[0] == "regs":
            regs.update(seg[1])
            drive_regs(dut, seg[1])
            model.write(seg[1])
        elif seg[0] == "beats":
            await video.send(*seg[1:])
            model.feed(*seg[1:])
            await check_counters(dut, model)
        else:
            await settle()
            await reset(dut)
            model.reset(regs)


# ---------------------------------------------------------------------------------------------
# Port drivers

class Video:
    """Drives s_axis_video beats with random idle cycles (handshake sampled at the rising edge, as
    cocotbext-axi does; its AxiStreamSource cannot send a line without tlast, which cut lines need).
    Counts SOF stalls and flags any stall of a beat that is not a SOF; fails when a beat waits longer
    than limit cycles."""

    def __init__(self, dut, rng, idle, limit):
        self.clk, self.rng, self.idle, self.limit = dut.clk, rng, idle, limit
        self.tdata, self.tvalid, self.tuser, self.tlast, self.tready = (
            getattr(dut, "s_axis_video_" + n) for n in ("tdata", "tvalid", "tuser", "tlast", "tready"))
        self.tvalid.value = 0
        self.sof_stalls = 0
        self.bad_stalls = 0

    async def send(self, data, user, last):
        for d, u, t in zip(data.tolist(), user.tolist(), last.tolist()):
            while self.idle and self.rng.random() < self.idle:
                self.tvalid.value = 0
                await RisingEdge(self.clk)
            self.tdata.value, self.tuser.value, self.tlast.value, self.tvalid.value = d, u, t, 1
            await RisingEdge(self.clk)
            waited = 0
            while not self.tready.value:
                if u:
                    self.sof_stalls += 1
                else:
                    self.bad_stalls += 1
                waited += 1
                assert waited <= self.limit, f"a beat (SOF {u}) waited {self.limit} cycles for tready"
                await RisingEdge(self.clk)
        self.tvalid.value = 0


class PageSide:
    """lirs_regs' side of lirs_stream: after each SOF its bank's register page is busy for 1 .. 16
    cycles (a copy takes 16); no descriptor of a bank may be offered while its page is busy."""

    def __init__(self, dut, rng):
        self.dut, self.rng = dut, rng
        dut.page_busy.value = 0

    async def run(self):
        dut, left = self.dut, [0, 0]
        while True:
            await RisingEdge(dut.clk)
            busy = int(dut.page_busy.value)
            assert not (int(dut.desc_valid.value) and busy >> int(dut.desc_bank.value) & 1), \
                "a descriptor offered while its register page is busy"
            left = [max(n - 1, 0) for n in left]
            if int(dut.sof.value):
                left[int(dut.sof_bank.value)] = int(self.rng.integers(1, 17))
            dut.page_busy.value = (left[0] > 0) | (left[1] > 0) << 1


class PostSide:
    """The post-frame stage's side of the descriptor and line-table ports: accepts each descriptor under
    random backpressure, checks that its fields hold still while waiting, reads the whole bank (in a
    random order), holds the bank a random time, then pulses rd_release. While it offers desc_ready the
    read address is 0: what it returns after an accept must already be the new bank's run 0."""

    def __init__(self, dut, rng, fields, ready=0.5, hold=8):
        self.dut, self.rng, self.ready, self.hold = dut, rng, ready, hold
        self.fields = {name: getattr(dut, "desc_" + name) for name in fields}
        self.got = []                # (descriptor fields, runs list)
        dut.desc_ready.value = 0
        dut.rd_release.value = 0
        dut.rd_addr.value = 0

    async def run(self):
        dut, clk = self.dut, self.dut.clk
        waiting = None
        while True:
            take = waiting is not None and self.rng.random() < self.ready
            dut.desc_ready.value = take
            dut.rd_addr.value = 0
            await RisingEdge(clk)
            if not dut.desc_valid.value:
                assert waiting is None, "desc_valid dropped before the descriptor was accepted"
                continue
            desc = {k: int(s.value) for k, s in self.fields.items()}
            desc["bank"] = int(dut.desc_bank.value)
            assert waiting is None or desc == waiting, f"descriptor changed while waiting: {waiting} -> {desc}"
            if not take:
                waiting = desc
                continue
            waiting = None
            dut.desc_ready.value = 0
            await cycles(dut, 2)
            first = self.sample()
            runs = await self.read_bank(desc["n_runs"])
            assert not desc["n_runs"] or first == runs[0], "run 0 read in the accept cycle"
            await cycles(dut, int(self.rng.integers(0, self.hold + 1)))
            dut.rd_release.value = 1
            await RisingEdge(clk)
            dut.rd_release.value = 0
            self.got.append((desc, runs))

    def sample(self):
        """(y, xa, xb) on the read port."""
        p = params()
        v = int(self.dut.rd_data.value)
        mask = (1 << p.XW) - 1
        return (v >> (2 * p.XW), v & mask, (v >> p.XW) & mask)

    async def read_bank(self, n_runs):
        """Read data follows its address by two cycles."""
        order = self.rng.permutation(n_runs).tolist()
        runs = [None] * n_runs
        pending = [None, None]       # addresses of the last two cycles, oldest first
        for s in range(n_runs + 2):
            addr = order[s] if s < n_runs else None
            if addr is not None:
                self.dut.rd_addr.value = addr
            await RisingEdge(self.dut.clk)
            pending.append(addr)
            prev = pending.pop(0)
            if prev is not None:
                runs[prev] = self.sample()
        return runs


def check_post(got, want, names):
    """Compare what PostSide received with the model's frames, in order."""
    assert len(got) == len(want), f"{len(got)} descriptors, model closed {len(want)} frames"
    for i, ((desc, runs), e) in enumerate(zip(got, want)):
        compare({k: desc[k] for k in names}, e, f"frame {i} descriptor")
        assert runs == e["runs"], f"frame {i} runs: got {runs} want {e['runs']}"


# ---------------------------------------------------------------------------------------------
# Events as frame_ctrl hands them to line_table

EV_NAMES = ("sof", "bank", "pix", "part", "x", "y", "eol", "cut", "cut_y", "close")


def event_frames(rng, p, n):
    """Frames whose every pixel is accepted, as (lines of part bits, end): lines after line 0 are at
    most as long as it; end 'eol' closes the frame at its FRAME_H-th EOL, 'sof' at the next SOF,
    'cut' at the next SOF with the last line cut short. The last frame ends 'eol'."""
    out = []
    for i in range(n):
        h = int(rng.choice([1, 1, 2, rng.integers(1, min(p.MAX_H, 20) + 1)]))
        w = int(rng.choice([1, 1, 2, rng.integers(1, min(p.MAX_W, 24) + 1)]))
        lens = [w] + [w if rng.random() < 0.7 else int(rng.integers(1, w + 1)) for _ in range(h - 1)]
        density = rng.choice([0.0, 0.3, 0.7, 1.0])
        lines = [rng.random(n) < density for n in lens]
        end = "eol" if i == n - 1 else str(rng.choice(["eol", "sof", "cut"]))
        if end == "cut":
            lines[-1] = lines[-1][:int(rng.integers(1, len(lines[-1]) + 1))]
        out.append((lines, end))
    return out


def corner_frame(rng, p):
    """MAX_H lines, the first and the last MAX_W pixels long, the others one pixel: the largest
    coordinates at a few thousand beats (the last pixel is part, so they are reached)."""
    lens = [p.MAX_W] + [1] * (p.MAX_H - 2) + [p.MAX_W]
    lines = [rng.random(n) < 0.5 for n in lens]
    lines[-1][-1] = True
    return lines, "eol"


def frame_events(p, frames):
    """Per-beat events of event_frames (banks alternate from 0) and the model's expect() per frame."""
    evs, model, closed = [], FrameCtrl(p), []
    prev = None                                      # (bank, end, last line) of the previous frame
    for i, (lines, end) in enumerate(frames):
        bank = i % 2
        for y, line in enumerate(lines):
            for x, part in enumerate(line.tolist()):
                ev = dict.fromkeys(EV_NAMES, 0)
                ev.update(bank=bank, pix=1, part=int(part), x=x, y=y)
                if x == 0 and y == 0:
                    ev["sof"] = 1
                    if prev and prev[1] != "eol":
                        ev["close"] = 1 << prev[0]
                        ev["cut"], ev["cut_y"] = int(prev[1] == "cut"), prev[2]
                if x == len(line) - 1 and not (end == "cut" and y == len(lines) - 1):
                    ev["eol"] = 1
                    if end == "eol" and y == len(lines) - 1:
                        ev["close"] |= 1 << bank
                evs.append(ev)
        prev = (bank, end, len(lines) - 1)
        model.write("FRAME_H", len(lines) if end == "eol" else 0)
        closed += model.feed(*frame_beats([np.where(line, 255, 0) for line in lines], end == "cut"))
    return evs, [expect(fd, p) for fd in closed]


class Events:
    """Drives frame_ctrl's event outputs into line_table, one event per cycle or an idle
    cycle (probability idle). A SOF waits until can_open(bank); with alloc, the allocation pulse goes
    out in the cycle before the SOF event, as frame_ctrl's. Inputs change on the falling edge.
    run() fails after limit + IDLE_RUN cycles in a row without an event (a SOF waiting for its bank,
    or the end condition not coming)."""

    def __init__(self, dut, rng, limit, idle=0.0, can_open=None, alloc=False):
        self.dut, self.rng, self.idle, self.alloc = dut, rng, idle, alloc
        self.limit = limit + IDLE_RUN
        self.can_open = can_open or (lambda bank: True)
        self.sigs = {n: getattr(dut, "ev_" + n) for n in EV_NAMES if hasattr(dut, "ev_" + n)}
        self.cycle = 0
        self.on_cycle = []           # callbacks(cycle, event or None), called after driving each cycle
        self.drive(None)

    def drive(self, ev):
        for n, s in self.sigs.items():
            s.value = ev[n] if ev else 0

    async def run(self, evs, until=lambda: True):
        """Drive evs, then idle cycles until until() holds."""
        i, ready = 0, False          # ready: the SOF evs[i] may go out (its bank is allocated)
        waited = 0                   # cycles since the last event went out
        while i < len(evs) or not until():
            assert waited <= self.limit, f"no progress in {self.limit} cycles, at event {i} of {len(evs)}"
            await FallingEdge(self.dut.clk)
            ev = evs[i] if i < len(evs) else None
            if ev and ev["sof"] and not self.alloc:
                ready = self.can_open(ev["bank"])
            show = bool(ev) and (ready or not ev["sof"]) and not (self.idle and self.rng.random() < self.idle)
            self.drive(ev if show else None)
            waited = 0 if show else waited + 1
            if show:
                i, ready = i + 1, False
            if self.alloc:
                take = i < len(evs) and evs[i]["sof"] and not ready and self.can_open(evs[i]["bank"])
                self.dut.alloc.value = int(take)
                ready = ready or take
            for f in self.on_cycle:
                f(self.cycle, ev if show else None)
            self.cycle += 1
