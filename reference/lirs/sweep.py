# SPDX-License-Identifier: Apache-2.0
"""The paper's rotary-stage experiment (section 3.3) in simulation: one part turned step by step.

The first frame is the reference; every frame's measured rotation (its direction minus the reference's)
is compared with the rotation that was rendered.
"""

import math
import sys
import time
from dataclasses import asdict, dataclass

import numpy as np

from .angles import angle_diff, wrap180, wrap360
from .camera import CameraPose, aimed_at
from .errors import LirsError
from .scene import Placement, Scene, render

# Where the part sits: off the pixel grid's symmetry points, so that no frame is special.
OFFSET_PX = (0.27, 0.19)
MAX_FRAMES = 100_000      # a thousand turns in 1-degree steps


@dataclass
class SweepSpec:
    shape: str = "plate"
    size: float = 420.0          # longest extent in pixels (with a tilted camera: as seen at the ideal pose)
    width: int = 1628
    height: int = 1236
    start: float = 1.0
    stop: float = 360.0          # inclusive
    step: float = 1.0
    noise: float = 0.0
    blur: float = 0.0
    seed: int = 0
    tilt: tuple = None           # (alpha_deg, beta_deg) of the camera, None = ideal pose, pixel placements

    def __post_init__(self):
        if not (self.step > 0 and self.stop >= self.start):
            raise LirsError("a sweep needs step > 0 and stop >= start")
        if (self.stop - self.start) / self.step >= MAX_FRAMES:
            raise LirsError(f"a sweep takes at most {MAX_FRAMES} frames")
        if not self.size > 0:
            raise LirsError("the part size must be positive")

    def angles(self):
        n = int(math.floor((self.stop - self.start) / self.step + 1e-9)) + 1
        return [self.start + i * self.step for i in range(n)]

    def scene(self, angle):
        kw = dict(noise_sigma=self.noise, blur_sigma=self.blur, seed=self.seed)
        if self.tilt is None:
            x = (self.width - 1) / 2 + OFFSET_PX[0]
            y = (self.height - 1) / 2 + OFFSET_PX[1]
            return Scene(self.width, self.height, [Placement(self.shape, x, y, angle, self.size)], **kw)
        cam = CameraPose(width=self.width, height=self.height, alpha_deg=self.tilt[0], beta_deg=self.tilt[1])
        mm = cam.pixel_mm * -cam.tz / cam.f_mm          # mm per pixel at the ideal pose
        x, y = OFFSET_PX[0] * mm, OFFSET_PX[1] * mm
        return Scene(self.width, self.height, [Placement(self.shape, x, y, angle, self.size * mm)],
                     camera=aimed_at(cam, x, y), **kw)


class Progress:
    """A one-line progress bar on stderr (only on a terminal)."""

    def __init__(self, total, label="", stream=None, width=30):
        # sys.stderr when called, not when imported: it may have been replaced since
        self.total, self.label, self.stream, self.width = total, label, stream or sys.stderr, width
        self.enabled = self.stream.isatty()

    def update(self, done):
        if self.enabled:
            fill = self.width * done // max(self.total, 1)
            self.stream.write(f"\r{self.label} [{'#' * fill}{'.' * (self.width - fill)}] {done}/{self.total}")
            if done == self.total:
                self.stream.write("\n")
            self.stream.flush()


def main_object(objects):
    """The largest object of a frame, or None."""
    return max(objects, key=lambda o: o["area"]) if objects else None


def run(spec, measure, progress=None):
    """Rows (dict per angle) of a sweep; measure(gray) -> objects. Also returns the reference frame."""
    rows = []
    ref = None
    for i, angle in enumerate(spec.angles()):
        gray, _ = render(spec.scene(angle))
        t0 = time.perf_counter()
        objs = measure(gray)
        ms = (time.perf_counter() - t0) * 1e3
        obj = main_object(objs)
        if ref is None:
            if obj is None or obj["direction_deg"] is None:
                flags = " ".join(obj["status"]) if obj else "empty"
                raise LirsError(f"the reference frame (angle {angle:g}) has no measurable direction ({flags})")
            ref = dict(angle=angle, gray=gray, obj=obj, period=180.0 if "centrosymmetric" in obj["status"] else 360.0)
        truth = wrap360(angle - ref["angle"])
        measured = error = None
        if obj is not None and obj["direction_deg"] is not None:
            measured = wrap360(obj["direction_deg"] - ref["obj"]["direction_deg"])
            if ref["period"] == 180.0:
                measured, truth = wrap180(measured), wrap180(truth)
            error = angle_diff(measured, truth, ref["period"])
        rows.append(dict(angle=angle, truth=truth, measured=measured, error=error, time_ms=ms,
                         flags=" ".join(obj["status"]) if obj else "empty"))
        if progress:
            progress.update(i + 1)
    return rows, ref


def summary(rows, spec):
    errs = np.array([abs(r["error"]) for r in rows if r["error"] is not None])
    times = np.array([r["time_ms"] for r in rows])
    return {
        "spec": asdict(spec),
        "frames": len(rows),
        "measured": int(errs.size),
        "flagged": sum(1 for r in rows if r["flags"]),
        "max_abs_error_deg": float(errs.max()) if errs.size else None,
        "mean_abs_error_deg": float(errs.mean()) if errs.size else None,
        "rms_error_deg": float(np.sqrt(np.mean(errs ** 2))) if errs.size else None,
        "median_time_ms": float(np.median(times)),
        "mean_time_ms": float(times.mean()),
        "max_time_ms": float(times.max()),
    }
