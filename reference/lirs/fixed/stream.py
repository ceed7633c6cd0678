# SPDX-License-Identifier: Apache-2.0
"""The streaming stage (SPEC.md section 3): frame_ctrl, binarize and the runs; parts.py groups them.

`FrameCtrl` consumes AXI4-Stream video beats (tdata, tuser = start of frame, tlast = end of line) in
chunks of any size, exactly as the hardware sees them, and returns every frame it closes as a
`FrameData`. Runs of equal-length complete lines are handled as 2-D blocks and everything else line by
line; both paths go through the same `_lines`, so they cannot disagree.
"""

from dataclasses import dataclass, field

import numpy as np

from .layout import OPTIONAL, REGS

LEN_MAX = (1 << 16) - 1          # line-length and line counters are 16-bit, saturating


def default_regs():
    return {name: reset for name, (_, access, reset, _) in REGS.items() if access == "rw"}


def binarize(pixels, regs):
    """Part pixel: g >= THRESHOLD, or g < THRESHOLD when CTRL.POLARITY is set."""
    b = pixels >= regs["THRESHOLD"]
    return ~b if regs["CTRL"] & 1 else b


def line_runs(b):
    """Runs of a 2-D boolean block, one row per line: (row, first x, last x), in stream order."""
    w = b.shape[1] + 1
    edges = np.flatnonzero(np.diff(np.pad(b, ((0, 0), (1, 1))).view(np.int8), axis=1))
    # in every padded line the edges alternate: run start (0 -> 1), run end (1 -> 0)
    rows, first = np.divmod(edges[0::2], w)
    return rows.astype(np.int64), first.astype(np.int64), edges[1::2].astype(np.int64) % w - 1


def faulhaber(n, order=3):
    """F_p(n) = sum_{x=0..n} x^p for p = 0..order <= 4 (F_p(-1) = 0); exact in int64 for n < 2^12 up to
    order 3, order 4 needs Python ints (object arrays)."""
    f1 = n * (n + 1) // 2
    f2 = n * (n + 1) * (2 * n + 1) // 6
    return (n + 1, f1, f2, f1 * f1, f2 * (3 * n * (n + 1) - 1) // 5)[:order + 1]


@dataclass
class FrameData:
    """A closed frame as the streaming stage sees it: its latched registers, flags, geometry and runs."""
    regs: dict
    frame_id: int
    flags: set = field(default_factory=set)
    width: int = 0                   # W_f
    height: int = 0                  # H_f
    runs: tuple = ()                 # (y, first x, last x) arrays of every run of the frame


class _Frame:
    """frame_ctrl state of the frame being streamed."""

    def __init__(self, regs, frame_id, flags, params):
        self.data = FrameData(dict(regs), frame_id, set(flags))
        self.p = params
        self.y = 0                   # complete (or cut) lines so far, saturating
        self.w_ref = None            # saturated length of the first line
        self.partial = []            # pixels of the current, unfinished line
        self.x = 0
        self.chunks = []             # run arrays per processed block

    def _lines(self, block, length, cut=False):
        """Process complete lines (rows of block, all of the given length) starting at line self.y."""
        p, f = self.p, self.data.flags
        if self.w_ref is None and not cut:
            self.w_ref = min(length, LEN_MAX)
        if cut or (self.y > 0 and min(length, LEN_MAX) != self.w_ref):
            f.add("bad_line")
        lim = p.MAX_W if self.w_ref is None else min(self.w_ref, p.MAX_W)
        if length > p.MAX_W:
            f.add("oversize")
        rows = max(0, min(block.shape[0], p.MAX_H - self.y))
        if rows < block.shape[0]:
            f.add("oversize")
        r, a, b = line_runs(binarize(block[:rows, :min(length, lim)], self.data.regs))
        self.chunks.append((r + self.y, a, b))
        self.y = min(self.y + block.shape[0], LEN_MAX)

    def pixels(self, d):
        self.partial.append(d)
        self.x += len(d)

    def end_line(self):
        d = np.concatenate(self.partial) if len(self.partial) != 1 else self.partial[0]
        self.partial, length, self.x = [], self.x, 0
        self._lines(d[None, :], length)

    def block(self, d, k, length):
        self._lines(d.reshape(k, length), length)

    def lines_left(self):
        fh = self.data.regs["FRAME_H"]
        return fh - self.y if fh else None

    def close(self, by_sof):
        """Close the frame: a line cut short counts as a (bad) line; returns the FrameData."""
        p, fd = self.p, self.data
        width_cut = self.x
        if self.x:
            d = np.concatenate(self.partial)
            self.partial, self.x = [], 0
            self._lines(d[None, :], len(d), cut=True)
        if by_sof and fd.regs["FRAME_H"]:
            fd.flags.add("truncated")
        fd.width = min(self.w_ref if self.w_ref is not None else width_cut, p.MAX_W)
        fd.height = min(self.y, p.MAX_H)
        if self.chunks:
            fd.runs = tuple(np.concatenate(c) for c in zip(*self.chunks))
        else:
            fd.runs = tuple(np.zeros(0, np.int64) for _ in range(3))
        return fd


class FrameCtrl:
    """frame_ctrl over a beat stream: register file, framing, faults; yields closed frames."""

    def __init__(self, params):
        self.p = params
        self.reset()

    def reset(self):
        self.regs = default_regs()
        self.frame = None
        self.pending = set()
        self.frame_id = 0
        self.dropped = 0

    def write(self, name, value):
        _, access, _, width = REGS[name]
        if access != "rw":
            raise ValueError(f"register {name} is read-only")
        if name in OPTIONAL and not self.p.has(OPTIONAL[name]):
            return                   # absent from this build: an unmapped offset
        self.regs[name] = int(value) & ((1 << width) - 1)

    def _open(self):
        self.frame = _Frame(self.regs, self.frame_id, self.pending, self.p)
        self.frame_id = (self.frame_id + 1) & 0xFFFF
        self.pending = set()

    def feed(self, data, user, last):
        """Consume one chunk of beats; return the FrameData of every frame closed in it."""
        data = np.asarray(data, dtype=np.uint8)
        user = np.asarray(user, dtype=bool)
        last = np.asarray(last, dtype=bool)
        n = len(data)
        sofs = np.flatnonzero(user)
        lasts = np.flatnonzero(last)
        closed = []
        i = 0
        while i < n:
            if user[i]:
                if self.frame is not None:
                    closed.append(self.frame.close(by_sof=True))
                self._open()
            nxt = np.searchsorted(sofs, i, side="right")
            s = int(sofs[nxt]) if nxt < len(sofs) else n          # next start of frame after beat i
            if self.frame is None:                           # outside a frame: drop up to the next SOF
                self.dropped += s - i
                self.pending.add("no_sof")
                i = s
                continue
            li = np.searchsorted(lasts, i)
            t = int(lasts[li]) if li < len(lasts) else n           # next end of line at or after beat i
            if t >= s:                                       # the line continues past this chunk or is cut
                self.frame.pixels(data[i:s])
                i = s
                continue
            fr = self.frame
            length = t - i + 1
            k = 1
            if fr.x == 0:                                    # count following lines of the same length
                m = min(len(lasts) - li, (s - i) // length)
                left = fr.lines_left()
                if left is not None:
                    m = min(m, left)
                run = lasts[li:li + m] == i - 1 + length * np.arange(1, m + 1)
                k = int(np.argmin(run)) if not run.all() else m
                k = max(k, 1)
            if fr.x == 0 and k > 1:
                fr.block(data[i:i + k * length], k, length)
                i += k * length
            else:
                fr.pixels(data[i:t + 1])
                fr.end_line()
                i = t + 1
            left = fr.lines_left()
            if left is not None and left <= 0:
                closed.append(fr.close(by_sof=False))
                self.frame = None
        return closed
