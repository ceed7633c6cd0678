# SPDX-License-Identifier: Apache-2.0
"""lirs_stream (frame_ctrl + line_table) against the golden model.

The testbench drives the video port (random idle cycles) and the register inputs, and plays the
post-frame stage: it accepts descriptors under random backpressure, checks that a waiting descriptor
holds still, reads the bank through its read port and releases it after a random time. Every
descriptor field (frame id, flags, W_f, H_f, n_runs, the overflow line y_f, latched registers) and every stored run {y, xb, xa} must equal the model's; DROPPED and in_frame are
checked after every beat segment; no beat but a SOF may ever wait, and a SOF no longer than the post
side takes to free a bank (stream_tb.bank_wait).
"""

import cocotb
import numpy as np
import pytest

import simlib
import stream_tb as tb
from lirs.fixed.layout import FLAGS

FIELDS = ("frame_id", "flags", "width", "height", "n_runs", "y_f")
STREAM_FLAGS = ("no_sof", "bad_line", "oversize", "truncated", "runs_full")


async def run_scenario(dut, rng, plan, idle=0.3, ready=0.5, hold=8, small=(40, 24), segs=()):
    """segs (play segments) first, then a video_scenario of plan."""
    p = tb.params()
    model = tb.Model(p)
    post = tb.PostSide(dut, rng, FIELDS, ready=ready, hold=hold)
    task = cocotb.start_soon(post.run())
    limit = tb.bank_wait(p, ready, hold)
    video = tb.Video(dut, rng, idle, limit)

    async def settle():                      # at most two frames (one per bank) are still to go
        await tb.wait_for(dut, lambda: len(post.got) >= len(model.frames) and not dut.desc_valid.value,
                          2 * limit, f"{len(model.frames)} descriptors")

    await tb.play(dut, list(segs) + tb.video_scenario(rng, p, plan, small), video, model, settle)
    await settle()
    task.cancel()
    assert model.frames, "no frame closed"
    tb.check_post(post.got, model.frames, FIELDS)
    assert video.bad_stalls == 0, "a beat other than a SOF was stalled"
    dut._log.info(f"{len(model.frames)} frames, {video.sof_stalls} SOF stall cycles")
    return model, video


async def start(dut, rng):
    dut.s_axis_video_tvalid.value = 0
    cocotb.start_soon(tb.PageSide(dut, rng).run())
    await tb.start_clock(dut)


def seen_flags(model):
    return {name for name in FLAGS if any(w["flags"] >> FLAGS[name] & 1 for w in model.frames)}


def can_overflow(p):
    """A frame can hold more runs than the table (at most ceil(MAX_W / 2) per line), and doing so
    takes few enough beats (about 2 MAX_RUNS)."""
    return (p.MAX_W + 1) // 2 * p.MAX_H > p.MAX_RUNS and p.MAX_RUNS <= 4096


@cocotb.test()
async def random_streams(dut):
    rng = tb.make_rng(dut, "random_streams")
    await start(dut, rng)
    await run_scenario(dut, rng, tb.fault_plan(rng, 60 * tb.scale(), [f for f in tb.FAULTS if f != "runs"]))


@cocotb.test()
async def every_fault(dut):
    """Each fault several times (table overflow once); every stream flag must come up."""
    rng = tb.make_rng(dut, "every_fault")
    p = tb.params()
    await start(dut, rng)
    plan = [f for f in tb.FAULTS if f != "runs"] * 3 * tb.scale() + [None] * 10
    plan += ["runs"] * can_overflow(p)
    rng.shuffle(plan)
    model, _ = await run_scenario(dut, rng, plan)
    want = set(STREAM_FLAGS) - (set() if can_overflow(p) else {"runs_full"})
    assert want <= seen_flags(model), seen_flags(model)


@cocotb.test()
async def back_to_back_tiny(dut):
    """1x1, 1xN and Nx1 frames without idle cycles, descriptors taken at once."""
    rng = tb.make_rng(dut, "back_to_back_tiny")
    await start(dut, rng)
    await run_scenario(dut, rng, [None] * 150 * tb.scale(), idle=0.0, ready=1.0, hold=0, small=(3, 3))


@cocotb.test()
async def descriptor_backpressure(dut):
    """desc_ready rarely high: SOF beats wait for a bank; nothing is lost or repeated."""
    rng = tb.make_rng(dut, "descriptor_backpressure")
    await start(dut, rng)
    _, video = await run_scenario(dut, rng, [None] * 30 * tb.scale(), idle=0.0, ready=0.05, hold=30,
                                  small=(4, 4))
    assert video.sof_stalls > 0


@cocotb.test()
async def reset_mid_frame(dut):
    """A reset in a frame: no record for it, no_sof on the next frame, which is measured normally."""
    rng = tb.make_rng(dut, "reset_mid_frame")
    await start(dut, rng)
    model, _ = await run_scenario(dut, rng, [None, None, "reset", None, "reset", None, None])
    assert any(w["flags"] >> FLAGS["no_sof"] & 1 for w in model.frames)


@cocotb.test()
async def frames_at_the_limits(dut):
    """The widest and the tallest frames the parameters allow (stream_tb.edge_segments)."""
    rng = tb.make_rng(dut, "frames_at_the_limits")
    p = tb.params()
    await start(dut, rng)
    model, _ = await run_scenario(dut, rng, [None] * 4, segs=tb.edge_segments(rng, p))
    tb.check_edge_frames(model.frames, p)


@cocotb.test()
async def line_count_saturates(dut):
    """Frames of more than 65535 lines with FRAME_H = 0 (the next SOF closes them): the line count
    saturates at 65535, so no line past MAX_H is taken, not even after 65536 lines; H_f = MAX_H and
    oversize. A frame of one-pixel lines, one of two-pixel lines with one-pixel lines in the middle
    (bad_line) and a cut last line, then a small frame."""
    rng = tb.make_rng(dut, "line_count_saturates")
    p = tb.params()
    await start(dut, rng)
    model = tb.Model(p)
    regs = tb.random_regs(rng, 0)
    regs["THRESHOLD"] = max(1, regs["THRESHOLD"])            # at 0 every pixel is part
    thr, pol = regs["THRESHOLD"], regs["CTRL"]
    model.write(regs)
    tb.drive_regs(dut, model.ctrl.regs)
    post = tb.PostSide(dut, rng, FIELDS, ready=1.0, hold=0)
    task = cocotb.start_soon(post.run())
    limit = tb.bank_wait(p, 1.0, 0)
    video = tb.Video(dut, rng, 0.0, limit)

    async def send(data, user, last):
        await video.send(data, user, last)
        model.feed(data, user, last)

    async def settle():
        await tb.wait_for(dut, lambda: len(post.got) >= len(model.frames) and not dut.desc_valid.value,
                          2 * limit, f"{len(model.frames)} descriptors")

    async def hold_line(n, d):
        """n one-pixel lines of pixel d, one beat a clock held on the port (no beat inside a frame
        waits). No frame closes meanwhile, so PostSide, which polls every clock, sleeps."""
        nonlocal task
        await settle()
        task.cancel()
        await tb.hold_beat(dut, n, d, 0, 1)
        model.feed(np.full(n, d, np.uint8), np.zeros(n, bool), np.ones(n, bool))
        task = cocotb.start_soon(post.run())

    def lines(n, width, part):
        """n lines of width pixels, part pixels with probability part."""
        return list(tb.grey(rng, (rng.random((n, width)) < part) ^ bool(pol), thr))

    total, head, tail = 0x10000 + 2, p.MAX_H + 2, 4
    for width in (1, 2):
        await send(*tb.frame_beats(lines(head, width, 0.5)))
        await hold_line(total - head - tail, int(rng.integers(0, 256)))
        # the last lines, mostly part pixels: a counter that wrapped would take them
        end = lines(tail, width, 0.8) + (lines(1, 1, 0.8) if width == 2 else [])
        data, user, last = tb.frame_beats(end, cut=width == 2)
        await send(data, np.zeros_like(user), last)
    await send(*tb.frame_beats(list(tb.picture(rng, 3, 4, thr, pol))))
    await send(np.zeros(1, np.uint8), np.ones(1, bool), np.zeros(1, bool))
    await settle()
    task.cancel()
    await tb.check_counters(dut, model)
    tb.check_post(post.got, model.frames, FIELDS)
    assert video.bad_stalls == 0, "a beat other than a SOF was stalled"
    flags = [{name for name in ("bad_line", "oversize") if w["flags"] >> FLAGS[name] & 1} for w in model.frames]
    assert flags == [{"oversize"}, {"bad_line", "oversize"}, set()], flags
    assert [w["height"] for w in model.frames[:2]] == [p.MAX_H] * 2


PARAMS = [(16, 16, 8), (64, 48, 4095), (2048, 2048, 4096)]
if simlib.level() == "full":
    PARAMS += [(4096, 4096, 65535), (100, 37, 2)]


@pytest.mark.parametrize("max_w,max_h,max_runs", PARAMS)
def test_lirs_stream(max_w, max_h, max_runs):
    simlib.run("lirs_stream", ["lirs_stream.v", "frame_ctrl.v", "line_table.v", "sdp_ram.v",
                              "lirs_check_params.v"],
               {"MAX_W": max_w, "MAX_H": max_h, "MAX_RUNS": max_runs}, test_module="test_lirs_stream")
