# SPDX-License-Identifier: Apache-2.0
"""part_label (SPEC.md section 3.3): the frame's runs grouped into parts, and the parts the core keeps.

Two runs of adjacent lines belong to the same part when their pixels touch, diagonals included
(8-connectivity, as the float reference's cv2.connectedComponents): [xa - 1, xb + 1] of one meets
[xa', xb'] of the other. A part is complete once a line passes without a run of it; parts complete in
the order of their last line, then of their leftmost pixel on that line. Parts smaller than MIN_BLOB are
specks, dropped and counted; of the others the first MAX_PARTS to complete are kept, the rest dropped,
counted and flagged `parts_full`. The line table (line_table, SPEC 3.4) stores the first MAX_RUNS runs
of the frame; a part with a run beyond them is `table_full`, and its moments cover its stored runs.
"""

from dataclasses import dataclass, field

import numpy as np

from .stream import faulhaber

COUNT_MAX = (1 << 16) - 1        # specks and dropped parts are 16-bit saturating counters


def connect(runs):
    """Part of every run, as the index of the part's first run (stream order)."""
    y, a, b = runs
    n = len(y)
    key = 1 << 16                                    # > MAX_W + 1: row-major keys of a run's ends
    ka, kb = y * key + a, y * key + b
    # run j touches the runs i of line y - 1 with xb_i >= xa_j - 1 and xa_i <= xb_j + 1: one index range
    lo = np.searchsorted(kb, (y - 1) * key + a - 1, "left")
    hi = np.searchsorted(ka, (y - 1) * key + b + 1, "right")
    parent = list(range(n))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for j in np.flatnonzero(hi > lo):
        for i in range(int(lo[j]), int(hi[j])):
            ri, rj = root(i), root(int(j))
            if ri != rj:
                parent[max(ri, rj)] = min(ri, rj)    # the root is the part's first run
    return np.array([root(i) for i in range(n)], dtype=np.int64)


@dataclass
class PartData:
    """One record's worth of a frame: a kept part (or the empty record of a frame that keeps none)."""
    regs: dict
    frame_id: int
    flags: set
    width: int                       # W_f, H_f of the frame
    height: int
    index: int = 0                   # completion order among the kept parts
    count: int = 0                   # parts kept in the frame
    specks: int = 0                  # parts below MIN_BLOB, dropped (saturating)
    dropped: int = 0                 # parts beyond MAX_PARTS, dropped (saturating)
    runs: tuple = (np.zeros(0, np.int64),) * 3       # every run of the part, stream order
    stored: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))   # the runs the line table holds

    def table(self):
        """The part's runs in the line table (stream order)."""
        return tuple(r[self.stored] for r in self.runs)

    @property
    def lost(self):
        return not self.stored.all()

    def bbox(self):
        """(xmin, xmax, ymin, ymax) of all the part's pixels, stored or not."""
        y, a, b = self.runs
        return int(a.min()), int(b.max()), int(y.min()), int(y.max())

    def row_sums(self):
        """Per-line sums s_p(y) = sum of x^p over the part's stored pixels: int64 (4, height)."""
        y, a, b = self.table()
        out = np.zeros((4, self.height), dtype=np.int64)
        for p, (lo, hi) in enumerate(zip(faulhaber(a - 1), faulhaber(b))):
            np.add.at(out[p], y, hi - lo)
        return out

    def moments(self):
        """Raw moments m_pq = sum_y y^q s_p(y), p + q <= 3, of the stored runs, as Python ints."""
        s = self.row_sums()
        y = np.arange(self.height, dtype=np.int64)
        return {f"m{p}{q}": int(np.dot(s[p], y ** q)) for p in range(4) for q in range(4 - p)}


def part_label(fd, p):
    """The PartData of every record of a closed frame (lirs.fixed.stream.FrameData), in record order."""
    y, a, b = fd.runs
    part = connect(fd.runs)
    stored = np.arange(len(y)) < p.MAX_RUNS
    area = np.bincount(part, weights=b - a + 1, minlength=len(y)).astype(np.int64)
    # completion order: the last line, then the leftmost pixel on it (the part's first run of that line)
    last_y = np.full(len(y), -1, np.int64)
    last_x = np.zeros(len(y), np.int64)
    for k in range(len(y)):
        r = part[k]
        if y[k] > last_y[r]:
            last_y[r], last_x[r] = y[k], a[k]
    roots = np.flatnonzero(part == np.arange(len(y)))
    roots = roots[np.lexsort((last_x[roots], last_y[roots]))]
    big = roots[area[roots] >= max(fd.regs["MIN_BLOB"], 1)]
    kept = big[:p.MAX_PARTS]
    specks = min(len(roots) - len(big), COUNT_MAX)
    dropped = min(len(big) - len(kept), COUNT_MAX)
    flags = set(fd.flags) | ({"parts_full"} if dropped else set())

    def record(index, mask):
        return PartData(dict(fd.regs), fd.frame_id, set(flags), fd.width, fd.height, index, len(kept), specks,
                        dropped, tuple(r[mask] for r in fd.runs), stored[mask])

    if not len(kept):
        return [record(0, np.zeros(len(y), bool))]
    return [record(i, part == r) for i, r in enumerate(kept)]
