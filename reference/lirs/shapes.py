# SPDX-License-Identifier: Apache-2.0
"""A library of flat workpieces as exact polygons.

Local coordinates have x to the right and y up (so angles are counterclockwise as on the screen) and the origin
at the exact area centroid of the polygon. Arcs are polygonised with edges no longer than `max_edge`, so a
circle rasterises as a circle while every moment stays exactly computable by Green's theorem.
Each builder returns [outer ring, *holes] for a part whose longest bounding-box side is about 1; get_shape
orients the rings, scales the part to `size` and moves its centroid to the origin.
"""

import math
from dataclasses import dataclass

import numpy as np

from .errors import LirsError
from .raster import signed_area

SYMMETRIES = ("none", "mirror", "centro", "kfold3")


@dataclass(frozen=True)
class Shape:
    name: str
    rings: tuple          # (k, 2) float arrays: outer rings counterclockwise, holes clockwise
    symmetry: str         # "none", "mirror", "centro" or "kfold3"


def polygon_moments(rings):
    """Exact area, centroid and central second moments of a polygon with holes (Green's theorem).

    mu20 = integral of (x - cx)^2 dA, mu11 of (x - cx)(y - cy), mu02 of (y - cy)^2, in the coordinates given.
    The orientation convention does not matter as long as holes run opposite to the outer rings.
    """
    o = np.concatenate(rings).mean(axis=0)      # sums about a nearby point avoid cancellation far from 0
    s = np.zeros(6)
    for r in rings:
        x0, y0 = r[:, 0] - o[0], r[:, 1] - o[1]
        x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
        cross = x0 * y1 - x1 * y0
        s += [cross.sum() / 2,
              ((x0 + x1) * cross).sum() / 6,
              ((y0 + y1) * cross).sum() / 6,
              ((x0 * x0 + x0 * x1 + x1 * x1) * cross).sum() / 12,
              ((x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * cross).sum() / 24,
              ((y0 * y0 + y0 * y1 + y1 * y1) * cross).sum() / 12]
    a, m10, m01, m20, m11, m02 = s if s[0] > 0 else -s
    cx, cy = m10 / a, m01 / a
    return dict(area=a, cx=cx + o[0], cy=cy + o[1], mu20=m20 - a * cx * cx, mu11=m11 - a * cx * cy,
                mu02=m02 - a * cy * cy)


def anisotropy(m):
    """|l1 - l2| / (l1 + l2) of the inertia tensor given by polygon_moments-style central moments."""
    return math.hypot(m["mu20"] - m["mu02"], 2 * m["mu11"]) / (m["mu20"] + m["mu02"])


def _arc(cx, cy, r, a0, a1, e):
    """Points on a circle from angle a0 to a1 (radians, either direction), both ends included."""
    n = max(1, math.ceil(abs(a1 - a0) * r / e))
    t = np.linspace(a0, a1, n + 1)
    return np.c_[cx + r * np.cos(t), cy + r * np.sin(t)]


def _ellipse(a, b, e, cx=0.0, cy=0.0):
    # A multiple of 4 vertices keeps the polygon as symmetric as the ellipse (centre and both axes).
    n = 4 * max(2, math.ceil(2 * math.pi * max(a, b) / (4 * e)))
    t = np.linspace(0.0, 2 * math.pi, n, endpoint=False)
    return np.c_[cx + a * np.cos(t), cy + b * np.sin(t)]


def _circle(cx, cy, r, e):
    return _ellipse(r, r, e, cx, cy)


def _rounded_rect(w, h, r, e):
    qx, qy = w / 2 - r, h / 2 - r
    corners = [(qx, qy, 0.0), (-qx, qy, 0.5 * math.pi), (-qx, -qy, math.pi), (qx, -qy, 1.5 * math.pi)]
    return np.concatenate([_arc(x, y, r, a, a + 0.5 * math.pi, e) for x, y, a in corners])


def _poly(*pts):
    return np.array(pts, dtype=np.float64)


def _plate(e):
    # The paper's part: a rounded plate with two holes of different diameters on its long axis.
    return [_rounded_rect(1.0, 0.5, 0.1, e), _circle(-0.27, 0.0, 0.11, e), _circle(0.3, 0.0, 0.055, e)]


def _l_bracket(e):
    return [_poly((0, 0), (1, 0), (1, 0.22), (0.22, 0.22), (0.22, 0.6), (0, 0.6))]


def _tee(e):
    return [_poly((-0.5, 0.2), (-0.5, 0), (-0.09, 0), (-0.09, -0.75), (0.09, -0.75), (0.09, 0), (0.5, 0), (0.5, 0.2))]


def _key(e):
    # Round bow with a hole, a shaft, and two teeth on one side of it.
    r, w = 0.18, 0.05
    xj = r + math.sqrt(r * r - w * w)
    a = math.asin(w / r)
    shaft = _poly((xj, -w), (0.62, -w), (0.62, -0.16), (0.70, -0.16), (0.70, -w), (0.78, -w), (0.78, -0.13),
                  (0.86, -0.13), (0.86, -w), (1.0, -w), (1.0, w), (xj, w))
    bow = _arc(r, 0.0, r, a, 2 * math.pi - a, e)[1:-1]
    return [np.concatenate([shaft, bow]), _circle(0.14, 0.0, 0.07, e)]


def _notched_disc(e):
    # A flattened disc with a deep rectangular notch: the notch must break the 180-degree symmetry clearly.
    ax, by, h, depth = 0.5, 0.35, 0.12, 0.45
    t = math.asin(h / by)
    n = max(8, math.ceil(2 * math.pi * ax / e))
    s = np.linspace(t, 2 * math.pi - t, n)
    rim = np.c_[ax * np.cos(s), by * np.sin(s)]
    x_in = ax - depth
    return [np.concatenate([rim, _poly((x_in, -h), (x_in, h))])]


def _crescent(e):
    big, small, d = 0.5, 0.42, 0.25
    xi = (big * big - small * small + d * d) / (2 * d)
    yi = math.sqrt(big * big - xi * xi)
    phi, psi = math.atan2(yi, xi), math.atan2(yi, xi - d)
    outer = _arc(0.0, 0.0, big, phi, 2 * math.pi - phi, e)
    inner = _arc(d, 0.0, small, 2 * math.pi - psi, psi, e)
    return [np.concatenate([outer[:-1], inner[:-1]])]


def _arrow(e):
    return [_poly((0, -0.1), (0.6, -0.1), (0.6, -0.3), (1, 0), (0.6, 0.3), (0.6, 0.1), (0, 0.1))]


def _rectangle(e):
    return [_poly((-0.5, -0.25), (0.5, -0.25), (0.5, 0.25), (-0.5, 0.25))]


def _parallelogram(e):
    return [_poly((-0.5, -0.2), (0.2, -0.2), (0.5, 0.2), (-0.2, 0.2))]


def _s_shape(e):
    # A block "S": centrosymmetric although it is far from convex.
    return [_poly((0.3, 0.5), (-0.3, 0.5), (-0.3, -0.1), (0.1, -0.1), (0.1, -0.3), (-0.3, -0.3), (-0.3, -0.5),
                  (0.3, -0.5), (0.3, 0.1), (-0.1, 0.1), (-0.1, 0.3), (0.3, 0.3))]


def _triangle(e):
    h = math.sqrt(3) / 2
    return [_poly((-0.5, -h / 3), (0.5, -h / 3), (0, 2 * h / 3))]


def _blade3(e):
    # Hub with three swept blades: 3-fold symmetric, no mirror line, isotropic inertia.
    hub, tip = 0.2, 0.58
    pts = []
    for k in range(3):
        c = 2 * math.pi * k / 3
        lo, hi = c - math.radians(28), c + math.radians(22)
        if k:
            pts.append(_arc(0.0, 0.0, hub, prev_hi, lo, e)[1:-1])
        pts.append(np.array([[hub * math.cos(lo), hub * math.sin(lo)],
                             [tip * math.cos(c + math.radians(8)), tip * math.sin(c + math.radians(8))],
                             [0.9 * tip * math.cos(c + math.radians(30)), 0.9 * tip * math.sin(c + math.radians(30))],
                             [hub * math.cos(hi), hub * math.sin(hi)]]))
        prev_hi = hi
    pts.append(_arc(0.0, 0.0, hub, prev_hi, 2 * math.pi - math.radians(28), e)[1:-1])
    return [np.concatenate(pts)]


_BUILDERS = {
    "plate": (_plate, "mirror"),
    "l_bracket": (_l_bracket, "none"),
    "tee": (_tee, "mirror"),
    "key": (_key, "none"),
    "notched_disc": (_notched_disc, "mirror"),
    "crescent": (_crescent, "mirror"),
    "arrow": (_arrow, "mirror"),
    "rectangle": (_rectangle, "centro"),
    "ellipse": (lambda e: [_ellipse(0.5, 0.3, e)], "centro"),
    "disc": (lambda e: [_circle(0.0, 0.0, 0.5, e)], "centro"),
    "s_shape": (_s_shape, "centro"),
    "parallelogram": (_parallelogram, "centro"),
    "triangle": (_triangle, "kfold3"),
    "blade3": (_blade3, "kfold3"),
}
SHAPE_NAMES = tuple(_BUILDERS)
SHAPE_SYMMETRY = {name: sym for name, (_, sym) in _BUILDERS.items()}


def _extent(rings):
    pts = np.concatenate(rings)
    return float(np.max(pts.max(axis=0) - pts.min(axis=0)))


def _oriented(ring, ccw):
    # signed_area is positive for counterclockwise rings in these y-up coordinates.
    return ring if (signed_area([ring]) > 0) == ccw else ring[::-1]


def get_shape(name, size, max_edge=0.5):
    """The workpiece `name` scaled so that its longest bounding-box side is `size`, centred on its centroid.

    `max_edge` bounds the length of the edges that approximate arcs, in the units of `size`.
    """
    if name not in _BUILDERS:
        raise LirsError(f"unknown shape {name!r}; known shapes: {', '.join(SHAPE_NAMES)}")
    if not (size > 0 and math.isfinite(size)):
        raise LirsError(f"shape size must be a positive number, not {size}")
    build, symmetry = _BUILDERS[name]
    unit = build(max_edge / size)
    if _extent(unit) < 1.0:              # scaling up would stretch the arc edges beyond max_edge
        unit = build(max_edge / size * _extent(unit))
    scale = size / _extent(unit)
    rings = [_oriented(r * scale, ccw=(i == 0)) for i, r in enumerate(unit)]
    m = polygon_moments(rings)
    centred = tuple(r - (m["cx"], m["cy"]) for r in rings)
    return Shape(name, centred, symmetry)
