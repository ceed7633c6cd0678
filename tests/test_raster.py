# SPDX-License-Identifier: Apache-2.0
"""Exact area coverage (lirs.raster) against independent references."""

import math

import numpy as np
import pytest
from matplotlib.path import Path

from lirs.raster import coverage, coverage_patch
from lirs.scene import Placement, part_rings
from lirs.shapes import SHAPE_NAMES, polygon_moments


def clip_area(ring, x0, y0):
    """Signed area of a ring clipped to the square [x0, x0 + 1] x [y0, y0 + 1] (Sutherland-Hodgman)."""
    pts = [tuple(p) for p in ring]
    for axis, bound, keep_below in ((0, x0, False), (0, x0 + 1, True), (1, y0, False), (1, y0 + 1, True)):
        inside = (lambda p: p[axis] <= bound) if keep_below else (lambda p: p[axis] >= bound)
        out = []
        for k, cur in enumerate(pts):
            prev = pts[k - 1]
            if inside(cur) != inside(prev):
                t = (bound - prev[axis]) / (cur[axis] - prev[axis])
                out.append((prev[0] + t * (cur[0] - prev[0]), prev[1] + t * (cur[1] - prev[1])))
            if inside(cur):
                out.append(cur)
        pts = out
        if not pts:
            return 0.0
    return 0.5 * sum(pts[k - 1][0] * p[1] - p[0] * pts[k - 1][1] for k, p in enumerate(pts))


def reference_coverage(rings, width, height):
    """Per-pixel exact coverage by clipping: slow, so only for pixels near an edge; the rest by inclusion."""
    ys, xs = np.mgrid[0:height, 0:width]
    inside = np.zeros((height, width), bool)
    for r in rings:
        inside ^= Path(r).contains_points(np.c_[xs.ravel(), ys.ravel()]).reshape(height, width)
    ref = inside.astype(np.float64)
    pts = np.concatenate([np.linspace(a, b, int(np.ceil(np.hypot(*(b - a)))) + 1)
                          for r in rings for a, b in zip(r, np.roll(r, -1, axis=0))])
    near = {(int(round(x)) + dx, int(round(y)) + dy) for x, y in pts for dx in (-1, 0, 1) for dy in (-1, 0, 1)}
    for i, j in near:
        if 0 <= i < width and 0 <= j < height:
            ref[j, i] = abs(sum(clip_area(r, i - 0.5, j - 0.5) for r in rings))
    return ref


@pytest.mark.parametrize("name,angle", [("plate", 17.0), ("key", 233.0), ("s_shape", 71.5), ("triangle", 300.0)])
def test_coverage_is_exact_per_pixel(name, angle):
    rings = part_rings(Placement(name, 20.3, 17.8, angle, 30.0))
    cov = coverage(rings, 42, 38)
    ref = reference_coverage(rings, 42, 38)
    assert np.abs(cov - ref).max() < 1e-9


def test_coverage_clips_at_the_canvas_border():
    rings = part_rings(Placement("plate", 3.2, 30.7, 40.0, 40.0))       # sticks out on the left
    w, h = 30, 45
    cov = coverage(rings, w, h)
    assert np.abs(cov - reference_coverage(rings, w, h)).max() < 1e-9
    assert cov.sum() < 0.9 * polygon_moments(rings)["area"]
    patch, x0, y0 = coverage_patch([r + (100.0, 0.0) for r in rings], w, h)   # wholly off the canvas
    assert patch.size == 0


def test_orientation_of_the_rings_does_not_matter():
    rings = part_rings(Placement("plate", 40.4, 33.1, 12.0, 60.0))
    cov = coverage(rings, 80, 70)
    assert np.abs(cov - coverage([r[::-1] for r in rings], 80, 70)).max() < 1e-12
    assert abs(cov.sum() - polygon_moments(rings)["area"]) < 1e-9 * cov.sum()


def test_coverage_agrees_with_16x16_supersampling():
    rings = part_rings(Placement("key", 50.2, 40.6, 33.0, 90.0))
    w, h, n = 100, 80, 16
    sub = (np.arange(n) + 0.5) / n - 0.5
    ys, xs = np.mgrid[0:h, 0:w]
    px = np.broadcast_to(xs[:, :, None, None] + sub, (h, w, n, n)).ravel()
    py = np.broadcast_to(ys[:, :, None, None] + sub[:, None], (h, w, n, n)).ravel()
    inside = np.zeros(px.size, bool)
    for r in rings:
        inside ^= Path(r).contains_points(np.c_[px, py])
    ss = inside.reshape(h, w, n * n).mean(axis=2)
    cov = coverage(rings, w, h)
    # A straight edge crosses at most 2n - 1 of the n x n sub-cells, each misjudged by at most 1/n^2.
    assert np.abs(ss - cov).max() <= (2 * n - 1) / n ** 2
    assert np.abs(ss - cov).mean() < 1e-3


@pytest.mark.parametrize("name", SHAPE_NAMES)
def test_coverage_moments_match_greens_theorem(name):
    size = 400.0
    rings = part_rings(Placement(name, 311.37, 262.81, 37.3, size))
    cov = coverage(rings, 640, 540)
    m = polygon_moments(rings)
    ys, xs = np.mgrid[0:540, 0:640]
    area = cov.sum()
    cx, cy = (cov * xs).sum() / area, (cov * ys).sum() / area
    assert abs(area - m["area"]) < 1e-9 * m["area"]
    assert math.hypot(cx - m["cx"], cy - m["cy"]) < 1e-6 * size
    # Pixel-centre sums plus each pixel's own inertia (1/12) match the exact moments up to the boundary
    # pixels' sub-pixel offsets, a term that shrinks as 1/size^2.
    scale = m["mu20"] + m["mu02"]
    mu20 = (cov * (xs - cx) ** 2).sum() + area / 12
    mu02 = (cov * (ys - cy) ** 2).sum() + area / 12
    mu11 = (cov * (xs - cx) * (ys - cy)).sum()
    for got, want in ((mu20, m["mu20"]), (mu11, m["mu11"]), (mu02, m["mu02"])):
        assert abs(got - want) < 5.0 / size ** 2 * scale
