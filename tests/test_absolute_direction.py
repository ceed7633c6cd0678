# SPDX-License-Identifier: Apache-2.0
"""The absolute direction convention, in every engine, against the exact polygons of the rendered parts.

direction_deg is the screen angle (counterclockwise, y up) of the vector from the centroid to the centroid
of the smaller side of the first candidate line that splits the part unequally (the paper's LIRS). The
truth here follows that definition on the exact polygon (Green's theorem, half-plane clipping), not the
raster: it does not use lirs.measure or lirs.fixed.
"""

import math

import numpy as np
import pytest

from lirs import engines, measure
from lirs.config import LirsConfig
from lirs.scene import Placement, Scene, render
from lirs.shapes import get_shape, polygon_moments

CFG = LirsConfig()
SIZE = 260
# (shape, pose angle): the arrow points along its pose angle, so its tail side is the smaller one
POSES = [("arrow", 0.0), ("arrow", 90.0), ("arrow", 200.0), ("arrow", 315.0),
         ("key", 0.0), ("key", 143.0), ("l_bracket", 20.0), ("l_bracket", 261.0)]
ENGINES = ("float", "fixed", "rtl", "hls")
TOL = 0.15           # degrees; worst measured 0.055 in every engine (the binary raster of 260 px parts)


def clip(ring, nx, ny):
    """Sutherland-Hodgman: the part of a ring where nx x + ny y > 0 (exact for any simple ring)."""
    out = []
    for p, q in zip(ring, np.roll(ring, -1, axis=0)):
        dp, dq = nx * p[0] + ny * p[1], nx * q[0] + ny * q[1]
        if dp > 0:
            out.append(p)
        if (dp > 0) != (dq > 0):
            out.append(p + (q - p) * dp / (dp - dq))
    return np.array(out)


def true_direction(name, angle):
    """The LIRS direction of the exact polygon at this pose, in screen degrees."""
    a = math.radians(angle)
    rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    rings = [r @ rot.T for r in get_shape(name, SIZE).rings]      # y up, centroid at the origin
    m = polygon_moments(rings)
    theta = 0.5 * math.atan2(2 * m["mu11"], m["mu20"] - m["mu02"])
    for n in range(1, CFG.iter_limit + 1):
        phi = theta + n * math.radians(CFG.alpha_deg)
        sides = []
        for sign in (1, -1):                 # the two sides of the line through the centroid along phi
            parts = [clip(r, -sign * math.sin(phi), sign * math.cos(phi)) for r in rings]
            sides.append(polygon_moments([p for p in parts if len(p) >= 3]))
        a1, a2 = sides[0]["area"], sides[1]["area"]
        if abs(a1 - a2) > CFG.eq_thr * m["area"]:
            s = sides[0] if a1 < a2 else sides[1]
            return math.degrees(math.atan2(s["cy"] - m["cy"], s["cx"] - m["cx"])) % 360.0
    raise AssertionError("no line splits the polygon unequally")


def test_arrow_truth_points_back_along_the_shaft():
    for name, angle in POSES[:4]:
        d = (true_direction(name, angle) - angle - 180.0) % 360.0
        assert min(d, 360.0 - d) < 1e-9


@pytest.fixture(scope="module")
def scene():
    """All poses in one frame, on a grid, at non-integer centres."""
    cols = 4
    step = int(SIZE * 1.5)
    parts = [Placement(name, step * (i % cols + 0.5) + 0.37, step * (i // cols + 0.5) + 0.61, angle, SIZE)
             for i, (name, angle) in enumerate(POSES)]
    img, _ = render(Scene(step * cols, step * 2, parts))
    return img, parts


@pytest.mark.parametrize("engine", ENGINES)
def test_direction_is_absolute(scene, engine):
    img, parts = scene
    objs = measure.measure_image(img, CFG) if engine == "float" else engines.measure_image(img, CFG, engine)
    assert len(objs) == len(parts)
    for obj, part in zip(sorted(objs, key=lambda o: (round(o["centroid"][1] / 100), o["centroid"][0])), parts):
        assert obj["centroid"] == pytest.approx([part.x, part.y], abs=0.5)
        assert obj["status"] == []
        want = true_direction(part.shape, part.angle_deg)
        err = (obj["direction_deg"] - want + 180.0) % 360.0 - 180.0
        assert abs(err) < TOL, (part.shape, part.angle_deg, obj["direction_deg"], want)
        assert obj["rotation_deg"] == pytest.approx(obj["direction_deg"] % 360.0, abs=1e-4)   # REF_ANGLE 0
