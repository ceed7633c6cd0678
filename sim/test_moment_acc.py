# SPDX-License-Identifier: Apache-2.0
"""moment_acc against the golden model: the ten raw moments and the bounding box of every frame.

frame_ctrl's events drive the module directly, up to one per cycle: frames of random size (1x1, 1xN,
Nx1, lines shorter than line 0), closed by their FRAME_H-th EOL, by the next SOF or by a SOF that cuts
the last line, back to back in alternating banks, descriptors taken late (frames closing while the
previous one waits), and frames with the largest coordinates. Each descriptor's moments are read as
post_frame's take_frame reads them, a limb a cycle on desc_next, the take in the cycle of the last limb.
"""

import cocotb
import pytest

import simlib
import stream_tb as tb

BOX = ("xmin", "xmax", "ymin", "ymax")


LATENCY = 3                          # a frame's results are final three cycles after its close event
HOLD = 4                             # a descriptor is taken up to HOLD cycles after it is offered


async def check_frames(dut, rng, frames, idle):
    """Stream the frames as events; take each closed frame's descriptor once offered (LATENCY cycles
    after its close event and after the previous take), at random up to HOLD cycles later, so that
    frames close while the previous one waits; compare with the model. As line_table's allocator, a
    bank is reopened only after its frame was taken. Returns the model's expect() of the frames."""
    p = tb.params()
    evs, want = tb.frame_events(p, frames)
    free = [True, True]
    closed = []                      # (bank, cycle of its close event), oldest first
    state = {"last_take": -1, "due": None, "limb": 0}
    got = []

    shifting = {}                    # the moments read so far, while the snapshot shifts (desc_next)
    limbs = [(m, i) for m, n in tb.moment_limbs(p) for i in range(n)]

    def on_cycle(cycle, ev):
        dut.desc_take.value = 0
        dut.desc_next.value = 0
        if ev and ev["sof"]:
            free[ev["bank"]] = False
        if ev and ev["close"]:
            # a SOF that closes the previous frame may close a FRAME_H = 1 frame too: older first
            for bank in sorted(range(2), key=lambda b: b == ev["bank"]):
                if ev["close"] >> bank & 1:
                    closed.append((bank, cycle))
        if closed and cycle >= closed[0][1] + LATENCY and cycle > state["last_take"]:
            if state["due"] is None:
                state["due"] = cycle + (int(rng.integers(HOLD + 1)) if rng.random() < 0.5 else 0)
            if cycle >= state["due"]:
                # take_frame: a limb a cycle (shifted at the next edge), then the take with the last
                name, i = limbs[state["limb"]]
                shifting[name] = shifting.get(name, 0) | int(dut.desc_limb.value) << (16 * i)
                state["limb"] += 1
                if state["limb"] < len(limbs):
                    dut.desc_next.value = 1
                    return
                got.append({**shifting, **{f: int(getattr(dut, "desc_" + f).value) for f in BOX}})
                shifting.clear()
                free[closed.pop(0)[0]] = True
                dut.desc_take.value = 1
                state.update(last_take=cycle, due=None, limb=0)

    # a SOF waits for its bank at most until the older frame's results are final and taken
    driver = tb.Events(dut, rng, 2 * (LATENCY + HOLD + 2 + len(limbs)), idle, can_open=lambda bank: free[bank])
    driver.on_cycle.append(on_cycle)
    await driver.run(evs, until=lambda: len(got) >= len(want))
    assert len(got) == len(want)
    for i, (g, w) in enumerate(zip(got, want)):
        tb.compare(g, w, f"frame {i}")
    return want


@cocotb.test()
async def back_to_back(dut):
    """Random frames at one event per cycle: every line end and frame end costs no cycle."""
    rng = tb.make_rng(dut, "back_to_back")
    await tb.start_clock(dut)
    await check_frames(dut, rng, tb.event_frames(rng, tb.params(), 400 * tb.scale()), idle=0.0)


@cocotb.test()
async def with_gaps(dut):
    rng = tb.make_rng(dut, "with_gaps")
    await tb.start_clock(dut)
    await check_frames(dut, rng, tb.event_frames(rng, tb.params(), 200 * tb.scale()), idle=0.4)


@cocotb.test()
async def largest_coordinates(dut):
    """x up to MAX_W - 1 and y up to MAX_H - 1, between small frames: corner_frame, and the widest and
    the tallest frames the parameters allow with parts in the far corner and far from the origin
    (stream_tb.edge_masks)."""
    rng = tb.make_rng(dut, "largest_coordinates")
    p = tb.params()
    await tb.start_clock(dut)
    frames = tb.event_frames(rng, p, 3)
    frames[1:1] = [tb.corner_frame(rng, p)] + [(list(mask), "eol") for mask in tb.edge_masks(rng, p)]
    want = await check_frames(dut, rng, frames, idle=0.0)
    corner, wide, _, tall = want[1:5]
    assert (corner["xmax"], corner["ymax"]) == (p.MAX_W - 1, p.MAX_H - 1)
    assert (wide["xmax"], wide["ymax"]) == (p.MAX_W - 1, wide["height"] - 1)
    assert (tall["xmax"], tall["ymax"]) == (tall["width"] - 1, p.MAX_H - 1)


PARAMS = [(16, 16), (100, 37), (2048, 2048)] + ([(4096, 4096), (16, 4096)] if simlib.level() == "full" else [])


@pytest.mark.parametrize("max_w,max_h", PARAMS)
def test_moment_acc(max_w, max_h):
    simlib.run("moment_acc", ["moment_acc.v"], {"MAX_W": max_w, "MAX_H": max_h}, test_module="test_moment_acc")
