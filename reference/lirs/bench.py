# SPDX-License-Identifier: Apache-2.0
"""Time per frame of the measurement engines on one rendered 1628x1236 frame with a single part.

A row is (name, callable(gray) -> angle in degrees); the median time over repeats is reported, with the
angle the row measured, so a row that times broken work shows it. The OpenCV-only baseline (threshold,
cv2.moments, principal axis) gives the axis modulo 180 degrees, the floor any LIRS implementation is
compared with; the LIRS rows give the direction of the frame's one part.
"""

import math
import statistics
import time

import cv2

from .measure import measure_image
from .scene import Placement, Scene, render

PAPER_MS = 62.1136     # the paper's mean time per angle: C++, OpenCV 3.2, i5-6300HQ, 1628x1236 (section 3.3.2)


def bench_frame(shape="plate", size=420.0, width=1628, height=1236, angle=37.0):
    scene = Scene(width, height, [Placement(shape, (width - 1) / 2 + 0.27, (height - 1) / 2 + 0.19, angle, size)])
    return render(scene)[0]


def opencv_axis(gray, threshold):
    """Axis angle (screen, degrees in [0, 180)) of the whole thresholded frame with OpenCV alone."""
    _, b = cv2.threshold(gray, threshold - 1, 255, cv2.THRESH_BINARY)
    m = cv2.moments(b, binaryImage=True)
    return math.degrees(-0.5 * math.atan2(2 * m["mu11"], m["mu20"] - m["mu02"])) % 180.0


def direction(objects):
    """The direction of a frame's one part (None when the frame has no single part with a direction)."""
    return objects[0]["direction_deg"] if len(objects) == 1 else None


def default_rows(cfg, pre):
    return [
        ("opencv threshold + moments (axis only)", lambda g: opencv_axis(g, cfg.threshold)),
        ("float LIRS, binary", lambda g: direction(measure_image(g, cfg, "binary", pre=pre))),
        ("float LIRS, subpixel", lambda g: direction(measure_image(g, cfg, "subpixel", pre=pre))),
    ]


def engine_rows(names, cfg, pre):
    """Rows for engines of lirs.engines (fixed, rtl, hls)."""
    from . import engines
    return [(f"{name} engine", lambda g, name=name: direction(engines.measure_image(g, cfg, name, pre)))
            for name in names]


def time_rows(rows, gray, repeats=30, warmup=2):
    """[{name, angle_deg, median_ms, min_ms, repeats}] for every row, timed one after another on the same frame."""
    out = []
    for name, fn in rows:
        for _ in range(warmup):
            angle = fn(gray)
        times = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            angle = fn(gray)
            times.append((time.perf_counter() - t0) * 1e3)
        out.append(dict(name=name, angle_deg=angle, median_ms=statistics.median(times), min_ms=min(times),
                        repeats=repeats))
    return out


def markdown(results, frame_desc):
    lines = [f"Time per frame, {frame_desc} (median of {results[0]['repeats']} runs)", "",
             "| engine | angle (deg) | median (ms) | min (ms) | frames/s | speed-up vs paper |",
             "| --- | ---: | ---: | ---: | ---: | ---: |",
             f"| paper: C++/OpenCV 3.2, i5-6300HQ (reported) | | {PAPER_MS:.2f} | | {1e3 / PAPER_MS:.0f} | 1.0 |"]
    for r in results:
        angle = "none" if r["angle_deg"] is None else f"{r['angle_deg']:.4f}"
        lines.append(f"| {r['name']} | {angle} | {r['median_ms']:.2f} | {r['min_ms']:.2f} | {1e3 / r['median_ms']:.0f} | "
                     f"{PAPER_MS / r['median_ms']:.1f} |")
    return "\n".join(lines)
