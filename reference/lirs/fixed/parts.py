# SPDX-License-Identifier: Apache-2.0
"""part_label (SPEC.md section 4.1): the stored runs of a frame grouped into parts, and the parts kept.

The post-frame stage labels the line table, not the stream: two stored runs of adjacent lines belong to
the same part when their pixels touch, diagonals included (8-connectivity, as the float reference's
cv2.connectedComponents): [xa - 1, xb + 1] of one meets [xa', xb'] of the other. Parts are ordered by
their last line, then by their leftmost pixel on it (the order in which a pass down the frame finds
them complete). Parts smaller than MIN_BLOB are specks, dropped and counted; of the others the first
MAX_PARTS are kept, the rest dropped, counted and flagged `parts_full`. When the table overflowed
(`runs_full`, at the line of its first run not stored), the parts on that line or the line above may
have lost pixels: they are `table_full`.
"""

from dataclasses import dataclass, field

import numpy as np

from .stream import faulhaber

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
    index: int = 0                   # order among the kept parts
    count: int = 0                   # parts kept in the frame
    specks: int = 0                  # parts below MIN_BLOB, dropped
    dropped: int = 0                 # parts beyond MAX_PARTS, dropped
    runs: tuple = (np.zeros(0, np.int64),) * 3       # the part's stored runs, stream order

    @property
    def cut(self):
        return "table_full" in self.flags

    def bbox(self):
        """(xmin, xmax, ymin, ymax) of the part's pixels."""
        y, a, b = self.runs
        return int(a.min()), int(b.max()), int(y.min()), int(y.max())

    def row_sums(self):
        """Per-line sums s_p(y) = sum of x^p over the part's pixels: int64 (4, height)."""
        y, a, b = self.runs
        out = np.zeros((4, self.height), dtype=np.int64)
        for p, (lo, hi) in enumerate(zip(faulhaber(a - 1), faulhaber(b))):
            np.add.at(out[p], y, hi - lo)
        return out

    def moments(self):
        """Raw moments m_pq = sum_y y^q s_p(y), p + q <= 3, as Python ints."""
        s = self.row_sums()
        y = np.arange(self.height, dtype=np.int64)
        return {f"m{p}{q}": int(np.dot(s[p], y ** q)) for p in range(4) for q in range(4 - p)}


def part_label(fd, p):
    """The PartData of every record of a closed frame (lirs.fixed.stream.FrameData), in record order."""
    table = tuple(r[:p.MAX_RUNS] for r in fd.runs)
    y, a, b = table
    n = len(y)
    part = connect(table)
    area = np.bincount(part, weights=b - a + 1, minlength=n).astype(np.int64)
    # the order: the last line, then the leftmost pixel on it (the part's first run of that line)
    last_y = np.full(n, -1, np.int64)
    last_x = np.zeros(n, np.int64)
    for k in range(n):
        r = part[k]
        if y[k] > last_y[r]:
            last_y[r], last_x[r] = y[k], a[k]
    roots = np.flatnonzero(part == np.arange(n))
    roots = roots[np.lexsort((last_x[roots], last_y[roots]))]
    big = roots[area[roots] >= max(fd.regs["MIN_BLOB"], 1)]
    kept = big[:p.MAX_PARTS]
    specks, dropped = len(roots) - len(big), len(big) - len(kept)     # < 2^16: at most MAX_RUNS parts
    flags = set(fd.flags) | ({"parts_full"} if dropped else set())
    full = len(fd.runs[0]) > p.MAX_RUNS
    if full:
        flags.add("runs_full")
        y_f = int(fd.runs[0][p.MAX_RUNS])             # the line of the first run not stored

    def record(index, mask, root=None):
        cut = full and root is not None and last_y[root] >= y_f - 1
        return PartData(dict(fd.regs), fd.frame_id, flags | ({"table_full"} if cut else set()), fd.width,
                        fd.height, index, len(kept), specks, dropped, tuple(r[mask] for r in table))

    if not len(kept):
        return [record(0, np.zeros(n, bool))]
    return [record(i, part == r, r) for i, r in enumerate(kept)]
