# SPDX-License-Identifier: Apache-2.0
"""Exact area coverage of polygons on the pixel grid.

Pixel (i, j) is the unit square [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5] (x right, y down). The coverage of a
pixel is the exact area of the polygon inside that square, computed with the accumulate-then-prefix-sum scheme
of font rasterisers: every edge is cut at the pixel grid lines, each piece (which lies inside one cell) adds its
signed height to that cell and its right neighbour in proportion to where it sits across the cell, and a
cumulative sum along each row turns those deltas into covered areas. The result is exact for straight edges, so
a polygon's coverage sums to its area up to rounding.
"""

import numpy as np


def _grid_cuts(a, b):
    """Parameters t in (0, 1) where the edges a -> b (1-D coordinates) cross integer lines, with edge indices."""
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    first = np.floor(lo) + 1.0
    count = np.maximum(np.ceil(hi) - first, 0).astype(np.int64)
    edge = np.repeat(np.arange(a.size), count)
    start = np.cumsum(count) - count
    k = first[edge] + (np.arange(edge.size) - start[edge])
    return edge, (k - a[edge]) / (b - a)[edge]


def signed_area(rings):
    """Shoelace area of rings in their own orientation: > 0 for counterclockwise rings in y-up axes
    (which are clockwise on a y-down screen)."""
    total = 0.0
    for r in rings:
        x, y = r[:, 0], r[:, 1]
        total += 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))
    return total


def coverage_patch(rings, width, height):
    """Coverage of the canvas window the rings span: (patch, x0, y0), patch[r, c] is pixel (x0 + c, y0 + r).

    Outer rings and holes must have opposite orientations; which one is outer is taken from the sign of the
    total area. Parts of the polygon outside the canvas are cut off. An empty window gives a (0, 0) patch.
    """
    rings = [np.asarray(r, dtype=np.float64).reshape(-1, 2) for r in rings]
    a = np.concatenate(rings) + 0.5          # cell (i, j) becomes [i, i + 1] x [j, j + 1]
    b = np.concatenate([np.roll(r, -1, axis=0) for r in rings]) + 0.5
    x0 = int(np.clip(np.floor(a[:, 0].min()), 0, width))
    x1 = int(np.clip(np.ceil(a[:, 0].max()), 0, width))
    y0 = int(np.clip(np.floor(a[:, 1].min()), 0, height))
    y1 = int(np.clip(np.ceil(a[:, 1].max()), 0, height))
    if x1 <= x0 or y1 <= y0:
        return np.zeros((0, 0)), x0, y0

    n = a.shape[0]
    ex, tx = _grid_cuts(a[:, 0], b[:, 0])
    ey, ty = _grid_cuts(a[:, 1], b[:, 1])
    edge = np.concatenate([np.arange(n), np.arange(n), ex, ey])
    t = np.concatenate([np.zeros(n), np.ones(n), tx, ty])
    order = np.lexsort((t, edge))
    edge, t = edge[order], t[order]
    p = a[edge] + t[:, None] * (b - a)[edge]
    same = edge[1:] == edge[:-1]             # consecutive cut points of one edge bound a piece
    p0, p1 = p[:-1][same], p[1:][same]
    dy = p1[:, 1] - p0[:, 1]
    mid = 0.5 * (p0 + p1)
    cx = np.floor(mid[:, 0])
    cy = np.floor(mid[:, 1]).astype(np.int64) - y0
    frac = mid[:, 0] - cx                    # where the piece sits across its cell
    keep = (cy >= 0) & (cy < y1 - y0) & (dy != 0)
    cols = x1 - x0
    stride = cols + 3                        # one spill column left (clipped parts) and two right
    c = np.clip(cx[keep].astype(np.int64) - x0, -1, cols) + 1
    base = cy[keep] * stride + c
    size = (y1 - y0) * stride
    acc = np.bincount(base, dy[keep] * (1.0 - frac[keep]), size) + np.bincount(base + 1, dy[keep] * frac[keep], size)
    patch = np.cumsum(acc.reshape(y1 - y0, stride), axis=1)[:, 1:cols + 1]
    # A downward edge covers the cells to its right: rings counterclockwise on screen (shoelace < 0) come out positive.
    if signed_area(rings) > 0:
        patch = -patch
    return np.clip(patch, 0.0, 1.0), x0, y0


def coverage(rings, width, height):
    """Exact covered area (0..1) of every pixel of a width x height canvas, as float64 (height, width)."""
    out = np.zeros((height, width))
    patch, x0, y0 = coverage_patch(rings, width, height)
    out[y0:y0 + patch.shape[0], x0:x0 + patch.shape[1]] = patch
    return out
