# SPDX-License-Identifier: Apache-2.0
"""The parts of a binary frame as the tests expect them (SPEC 3.3), from OpenCV's 8-connected components
rather than the model's run graph."""

from dataclasses import dataclass

import cv2
import numpy as np


@dataclass
class Expected:
    kept: list              # boolean masks of the kept parts, in completion order
    specks: int
    dropped: int


def expected_parts(mask, min_blob=16, max_parts=16):
    """The kept parts (ordered by last line, then leftmost pixel on it), specks and dropped parts."""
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
    return Expected([lab == c for c in big[:max_parts]], n - 1 - len(big), len(big) - min(len(big), max_parts))


def moments_of(mask):
    """m_pq of a mask by definition, Python ints."""
    ys, xs = (v.astype(object) for v in np.nonzero(mask))
    return {f"m{p}{q}": int(sum(xs ** p * ys ** q)) for p in range(4) for q in range(4 - p)}
