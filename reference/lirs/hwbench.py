# SPDX-License-Identifier: Apache-2.0
"""Hardware rows of the measured tables: clock cycles of the RTL core from the Verilator harness
(sim/lirs_harness.cpp through lirs.engine_rtl), frame rates from the Fmax in build/synth/summary.json.

    python -m lirs.hwbench [--json FILE]          the same table as `lirs bench --hardware`

Every figure names the command that reproduces it: the harness replaying (and --check-ing against the
golden model) a case written to build/hwbench/, or the synthesis run that gave the Fmax.
"""

import argparse
import json
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

from . import board, engine_rtl, remc
from .bench import PAPER_MS, bench_frame
from .config import LirsConfig
from .engines import registers
from .errors import LirsError
from .fixed.cases import frame_events
from .fixed.params import Params
from .fixed.post import unpack
from .fixed.vectors import parse_records, write_case
from .pose_error import tilted_camera
from .scene import Placement, Scene, render, render_chessboard

ROOT = engine_rtl.ROOT
OUT = ROOT / "build" / "hwbench"
SUMMARY = ROOT / "build" / "synth" / "summary.json"
W, H = 1628, 1236
BACK_TO_BACK = 4
# (w, h, parts, runs) of the worst cases, None: MAX_PARTS, MAX_RUNS
WORST_CASES = ((640, 480, None, None), (W, H, None, None), (640, 480, 4, 256), (W, H, None, 3072))
PART_SIZES = (40, 100, 200, 400, 700, 1000)       # longest extent of the plate, pixels
SUMMARY_RE = re.compile(r"(\d+) records, (\d+) beats in (\d+) cycles \((\d+) input stalls\), ([\d.]+) Mbeat/s")


def harness(name, events, params=Params()):
    """Write case `name` (with the golden model's records) and replay it with --check.

    Returns (command, summary dict, [(record fields, latency cycles)])."""
    write_case(OUT, name, events, params)
    exe = engine_rtl.runner(params)
    vec = OUT / f"{name}.vec"
    done = subprocess.run([str(exe), "--check", str(vec)], capture_output=True, text=True)
    cmd = f"{exe.relative_to(ROOT)} --check {vec.relative_to(ROOT)}"
    m = SUMMARY_RE.search(done.stderr)
    if done.returncode or not m:
        raise LirsError(f"{cmd} failed: {(done.stderr.strip().splitlines() or ['?'])[-1]}")
    summary = dict(zip(("records", "beats", "cycles", "stalls"), map(int, m.groups()[:4])), mbeat_s=float(m[5]))
    words, extras = parse_records(done.stdout)
    return cmd, summary, [(unpack(w), e.get("latency_cycles")) for w, e in zip(words, extras)]


def frame(size=420.0):
    return bench_frame("plate", size, W, H)


def rows(summary_path=SUMMARY):
    """[{quantity, value, unit, command}] of the hardware table."""
    regs = registers(LirsConfig())
    out = []

    def row(quantity, value, unit, command):
        out.append(dict(quantity=quantity, value=value, unit=unit, command=command))

    cmd, s, recs = harness("single", frame_events(frame(), regs))
    lat = recs[0][1]
    row(f"one {W}x{H} frame: input cycles (beats + stalls)", s["beats"] + s["stalls"], "cycles", cmd)
    row("one frame: last beat to last record word (post-frame latency)", lat, "cycles", cmd)
    row("one frame: first beat to last record word", s["beats"] + s["stalls"] + lat, "cycles", cmd)
    row("harness simulation speed", s["mbeat_s"], "Mbeat/s", cmd)

    beats = frame_events(frame(), regs)
    cmd, s, recs = harness("back_to_back", beats + [beats[-1]] * (BACK_TO_BACK - 1))
    row(f"{BACK_TO_BACK} back-to-back frames: input stalls", s["stalls"], "cycles", cmd)
    per_frame = (s["beats"] + s["stalls"]) / BACK_TO_BACK
    row(f"{BACK_TO_BACK} back-to-back frames: input cycles per frame", int(per_frame) if per_frame.is_integer()
        else round(per_frame, 1), "cycles", cmd)

    # the throughput's worst case: parts whose runs interleave row by row and that every candidate line
    # cuts into equal halves, so that every table pass runs for every part; a full table, and the
    # largest ones that hold
    p = Params()
    for w, h, n, runs in WORST_CASES:
        img = worst_case_frame(n or p.MAX_PARTS, runs or p.MAX_RUNS, w, h)
        beats = frame_events(img, regs)
        name = f"worst_case_{w}x{h}_parts{n or p.MAX_PARTS}_runs{runs or p.MAX_RUNS}"
        cmd, s, recs = harness(name, beats + [beats[-1]] * (BACK_TO_BACK - 1))
        per = [r for r in recs if r[0]["frame_id"] == 0]
        each = per[0][0]["n_runs"]
        table = "a full table" if not runs else f"{len(per) * each} runs"
        what = f"{BACK_TO_BACK} back-to-back {w}x{h} frames, each {len(per)} parts of {each} runs ({table}), " \
               "every candidate line walked"
        row(f"{what}: input stalls", s["stalls"], "cycles", cmd)
        row(f"the same: post-frame latency to the last record (the frame time is {img.size} cycles)",
            per[-1][1], "cycles", cmd)

    # MAX_PARTS plates of about 190 px (the size of parts that share a frame): latency per part, and
    # back to back
    beats = frame_events(parts_frame(p.MAX_PARTS), regs)
    cmd, s, recs = harness("parts", beats + [beats[-1]] * (BACK_TO_BACK - 1))
    recs = [r for r in recs if r[0]["frame_id"] == 0]
    lats = [lat for _, lat in recs]
    row(f"{len(recs)} plates of 190 px ({sum(f['n_runs'] for f, _ in recs)} runs) in one {W}x{H} frame: "
        "post-frame latency to the first / last record", f"{lats[0]} / {lats[-1]}", "cycles", cmd)
    row("the same: cycles per part after the first", round((lats[-1] - lats[0]) / max(1, len(lats) - 1)),
        "cycles", cmd)
    row(f"the same, {BACK_TO_BACK} frames back to back: input stalls", s["stalls"], "cycles", cmd)


    events = []
    for size in PART_SIZES:
        events += frame_events(frame(size), regs)
    cmd, s, recs = harness("latency", events)
    for f, lat in recs:
        h = f["ymax"] - f["ymin"] + 1
        row(f"post-frame latency, part of {h} rows, {f['n_runs']} runs", lat, "cycles", cmd)

    # the REMC build with the matrix of a camera tilted by (8, 8) degrees: the post-frame program passes
    # over the part's runs once for its moments and once a candidate line
    tilt = tilt_registers(8.0, 8.0)
    events = []
    for size in PART_SIZES:
        events += frame_events(frame(size), {**regs, **tilt})
    cmd, s, recs = harness("latency_remc", events, Params(REMC=1))
    for f, lat in recs:
        h = f["ymax"] - f["ymin"] + 1
        row(f"REMC build: post-frame latency, part of {h} rows, {f['n_runs']} runs (the frame time is {W * H} "
            "cycles)", lat, "cycles", cmd)
    beats = frame_events(frame(), {**regs, **tilt})
    cmd, s, recs = harness("back_to_back_remc", beats + [beats[-1]] * (BACK_TO_BACK - 1), Params(REMC=1))
    row(f"REMC build: {BACK_TO_BACK} back-to-back frames of a {recs[0][0]['ymax'] - recs[0][0]['ymin'] + 1}-row "
        "part: input stalls", s["stalls"], "cycles", cmd)

    fmax = synth_fmax(summary_path)
    for target, mhz, cmd in fmax:
        ms = W * H / (mhz * 1e3)
        row(f"{target}: frames per second at {mhz:.1f} MHz, {W}x{H} ({ms:.2f} ms per frame, "
            f"{PAPER_MS / ms:.1f}x the paper's {PAPER_MS:.1f} ms)", round(1e3 / ms, 1), "frames/s", cmd)
    if not fmax:
        row("frames per second at Fmax", None, "frames/s", "make synth (no build/synth/summary.json yet)")
    steps, _ = board.schedule(frame_events(frame(), regs))
    link = sum(len(data) for data, _ in steps)
    row(f"ULX3S link limit: {link} bytes per {W}x{H} frame at {board.BAUD / 1e6:g} Mbaud, 10 bits per byte "
        "(computed)", round(board.BAUD / 10 / link, 3), "frames/s", "lirs board send IMAGE --port /dev/ttyUSB0")
    return out


def tilt_registers(a, b):
    """The REMC registers of the matrix `lirs calibrate` finds for a camera tilted by (a, b) degrees."""
    pose = tilted_camera(a, b)
    board_img, _ = render_chessboard(pose, (9, 6), 10.0, blur_sigma=0.7)
    matrix, _ = remc.calibrate(board_img, (9, 6))
    return remc.to_registers(matrix, W, H)


def parts_frame(n, size=190.0):
    """A W x H frame of n plates of the given size in a grid, at different angles."""
    cols = math.ceil(math.sqrt(n))
    rows = math.ceil(n / cols)
    places = [Placement("plate", (k % cols + 0.5) * W / cols + 0.27, (k // cols + 0.5) * H / rows + 0.19,
                        37.0 + 21.0 * k, size) for k in range(n)]
    return render(Scene(W, H, places))[0]


def worst_case_frame(n, runs, w, h):
    """A w x h frame of n upright bars side by side that share `runs` runs, placed symmetrically about the
    frame centre (rectangles: centrosymmetric, so that every line through a centroid halves its part)."""
    pitch = w // n
    dash, rows = pitch * 5 // 8, runs // n
    img = np.zeros((h, w), np.uint8)
    x0 = (w - n * pitch + pitch - dash) // 2
    y0 = (h - rows) // 2
    for k in range(n):
        img[y0:y0 + rows, x0 + k * pitch:x0 + k * pitch + dash] = 255
    return img


def synth_fmax(path):
    """[(target, MHz, command)]: the slowest clock of the ECP5 core (speed grades 6 and 8, and with REMC)
    and of the ULX3S bitstream, if built."""
    try:
        targets = json.loads(Path(path).read_text())["targets"]
    except (OSError, ValueError, KeyError):
        return []
    out = []
    for name in ("ecp5-25k", "ecp5-25k-8", "ecp5-25k-remc", "ulx3s"):
        t = targets.get(name)
        if t and t["fmax_mhz"]:
            mhz = min(t["fmax_mhz"].values())
            if name == "ulx3s":                  # the board runs at its PLL clock, not at its Fmax
                mhz = min(mhz, t["freq_target_mhz"]) if t["status"] == "pass" else mhz
            out.append((f"{name} ({t['status']})", mhz, t["command"]))
    return out


def markdown(table):
    lines = ["RTL core (Verilator harness, cycle-accurate; frame rates from nextpnr's Fmax)", "",
             "| quantity | value | unit | reproduce with |", "| --- | ---: | --- | --- |"]
    for r in table:
        v = "-" if r["value"] is None else f"{r['value']:g}" if isinstance(r["value"], float) else str(r["value"])
        lines.append(f"| {r['quantity']} | {v} | {r['unit']} | `{r['command']}` |")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m lirs.hwbench", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--json", metavar="FILE")
    args = ap.parse_args(argv)
    try:
        table = rows()
        print(markdown(table))
        if args.json:
            Path(args.json).write_text(json.dumps(table, indent=1) + "\n")
    except (LirsError, OSError) as exc:
        print(f"lirs.hwbench: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
