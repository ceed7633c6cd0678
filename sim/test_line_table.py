# SPDX-License-Identifier: Apache-2.0
"""line_table against the golden model: runs ({y, xa, xb}), n_runs, runs_full and y_f of every frame, read
back through the read port, with the bank allocator and the descriptor handshake in the loop.

frame_ctrl's events drive the module directly (one per cycle or with gaps; SOFs allocate a bank the
cycle before, as frame_ctrl does, and wait while no bank is free); a model of the post-frame stage
accepts descriptors under random backpressure, reads the bank and releases it.
"""

import math

import cocotb
import numpy as np
import pytest

import simlib
import stream_tb as tb
from lirs.fixed.layout import FLAGS

FULL = 1 << FLAGS["runs_full"]


def dense_shape(p):
    """(lines, width) of a frame with every other pixel set and MAX_RUNS + 1 runs (ceil(w / 2) a line),
    nearly square; None if no frame of the parameters holds that many."""
    for w in (min(p.MAX_W, 2 * math.isqrt(p.MAX_RUNS) + 2), p.MAX_W):
        h = p.MAX_RUNS // ((w + 1) // 2) + 1
        if h <= p.MAX_H:
            return h, w
    return None


async def check_frames(dut, rng, frames, idle=0.0, ready=0.5, hold=8):
    """Returns the model's expect() of the frames."""
    p = tb.params()
    evs, want = tb.frame_events(p, frames)

    def can_open(bank):
        assert int(dut.next_bank.value) == bank, "banks must alternate"
        return bool(dut.next_free.value)

    post = tb.PostSide(dut, rng, ("n_runs", "full", "y_f"), ready=ready, hold=hold)
    task = cocotb.start_soon(post.run())
    driver = tb.Events(dut, rng, tb.bank_wait(p, ready, hold), idle, can_open=can_open, alloc=True)
    await driver.run(evs, until=lambda: len(post.got) >= len(want))
    task.cancel()
    dut.desc_ready.value = 0
    assert len(post.got) == len(want), f"{len(post.got)} descriptors, model closed {len(want)} frames"
    for i, ((desc, runs), w) in enumerate(zip(post.got, want)):
        tb.compare({"n_runs": desc["n_runs"], "full": desc["full"], "y_f": desc["y_f"]},
                   {"n_runs": w["n_runs"], "full": int(bool(w["flags"] & FULL)), "y_f": w["y_f"]}, f"frame {i}")
        assert runs == w["runs"], f"frame {i} runs: got {runs} want {w['runs']}"
        assert desc["bank"] == i % 2
    return want


async def start(dut):
    dut.alloc.value = 0
    dut.page_busy.value = 0
    await tb.start_clock(dut)


@cocotb.test()
async def back_to_back(dut):
    """One event per cycle; SOFs wait for a bank while the post side holds both."""
    rng = tb.make_rng(dut, "back_to_back")
    await start(dut)
    await check_frames(dut, rng, tb.event_frames(rng, tb.params(), 300 * tb.scale()))


@cocotb.test()
async def slow_post_side(dut):
    rng = tb.make_rng(dut, "slow_post_side")
    await start(dut)
    await check_frames(dut, rng, tb.event_frames(rng, tb.params(), 60 * tb.scale()), idle=0.3,
                       ready=0.1, hold=40)


@cocotb.test(skip=dense_shape(tb.params()) is None)
async def overflow(dut):
    """A frame with one run more than the table holds, between ordinary ones: the first MAX_RUNS runs
    are stored, runs_full is set with the line of the first run left out. (Skipped where no frame holds
    MAX_RUNS + 1 runs.)"""
    rng = tb.make_rng(dut, "overflow")
    p = tb.params()
    h, w = dense_shape(p)
    await start(dut)
    frames = tb.event_frames(rng, p, 4)
    frames.insert(2, ([np.arange(w) % 2 == 0 for _ in range(h)], "eol"))
    want = await check_frames(dut, rng, frames)
    assert len(want[2]["all_runs"]) > p.MAX_RUNS and want[2]["n_runs"] == p.MAX_RUNS, "no overflow"
    assert want[2]["flags"] & FULL, "runs_full not set"
    assert want[2]["y_f"] == want[2]["all_runs"][p.MAX_RUNS][0]


@cocotb.test()
async def frames_at_the_limits(dut):
    """The widest and the tallest frames the parameters allow (stream_tb.edge_masks), parts in the far
    corner and far from the origin, between small frames."""
    rng = tb.make_rng(dut, "frames_at_the_limits")
    p = tb.params()
    await start(dut)
    frames = [(list(mask), "eol") for mask in tb.edge_masks(rng, p)] + tb.event_frames(rng, p, 3)
    want = await check_frames(dut, rng, frames)
    assert max(xb for _, _, xb in want[0]["all_runs"]) == p.MAX_W - 1, "no run ends at x = MAX_W - 1"
    assert max(y for y, _, _ in want[2]["all_runs"]) == p.MAX_H - 1, "no run on line MAX_H - 1"


@cocotb.test()
async def reset_mid_frame(dut):
    """A reset in the middle of a frame frees both banks; the next frames start at bank 0."""
    rng = tb.make_rng(dut, "reset_mid_frame")
    p = tb.params()
    await start(dut)
    await check_frames(dut, rng, tb.event_frames(rng, p, 5))
    evs, _ = tb.frame_events(p, [tb.corner_frame(rng, p)])
    driver = tb.Events(dut, rng, tb.bank_wait(p, 1.0, 0), can_open=lambda bank: bool(dut.next_free.value),
                       alloc=True)
    await driver.run(evs[:int(rng.integers(1, len(evs)))])
    await tb.reset(dut)
    await check_frames(dut, rng, tb.event_frames(rng, p, 20))


PARAMS = [(16, 16, 2), (100, 37, 5), (2048, 2048, 4096)]
if simlib.level() == "full":
    PARAMS += [(16, 16, 65535), (4096, 4096, 4095), (64, 64, 8)]


@pytest.mark.parametrize("max_w,max_h,max_runs", PARAMS)
def test_line_table(max_w, max_h, max_runs):
    simlib.run("line_table", ["line_table.v", "sdp_ram.v", "lirs_check_params.v"],
               {"MAX_W": max_w, "MAX_H": max_h, "MAX_RUNS": max_runs}, test_module="test_line_table")
