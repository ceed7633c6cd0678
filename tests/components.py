# SPDX-License-Identifier: Apache-2.0
"""The parts of a binary frame as the tests expect them (SPEC 4.0), from OpenCV's 8-connected components
of the pixels the line table stores, rather than the model's run graph."""

from dataclasses import dataclass

import cv2
import numpy as np


@dataclass
class Expected:
    kept: list              # boolean masks of the kept parts, in order
    cut: list               # per kept part: it reaches the line where the table overflowed (table_full)
    specks: int
    dropped: int
    full: bool              # the frame has more than max_runs runs (runs_full)


def first_runs(mask, max_runs):
    """The pixels of the first max_runs runs of a mask in raster order, and the line of the next run
    (None when every run fits)."""
    out, k, y_f = np.zeros_like(mask), 0, None
    for y, row in enumerate(mask):
        edges = np.flatnonzero(np.diff(np.r_[0, row.astype(np.int8), 0]))
        for xa, xe in zip(edges[0::2], edges[1::2]):
            if k < max_runs:
                out[y, xa:xe] = True
            elif y_f is None:
                y_f = y
            k += 1
    return out, y_f


def expected_parts(mask, min_blob=16, max_parts=16, max_runs=4096):
    """The kept parts (ordered by last line, then leftmost pixel on it), specks and dropped parts."""
    mask, y_f = first_runs(mask, max_runs)
    n, lab = cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)
    ys, xs = np.nonzero(lab)
    k = lab[ys, xs]
    last = np.full(n, -1)
    np.maximum.at(last, k, ys)
    on_last = ys == last[k]
    left = np.full(n, mask.shape[1])
    np.minimum.at(left, k[on_last], xs[on_last])
    area = np.bincount(k, minlength=n)
    order = sorted(range(1, n), key=lambda c: (last[c], left[c]))
    big = [c for c in order if area[c] >= max(min_blob, 1)]
    kept = big[:max_parts]
    return Expected([lab == c for c in kept], [y_f is not None and last[c] >= y_f - 1 for c in kept],
                    n - 1 - len(big), len(big) - len(kept), y_f is not None)


def moments_of(mask):
    """m_pq of a mask by definition, Python ints."""
    ys, xs = (v.astype(object) for v in np.nonzero(mask))
    return {f"m{p}{q}": int(sum(xs ** p * ys ** q)) for p in range(4) for q in range(4 - p)}
