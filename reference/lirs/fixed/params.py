# SPDX-License-Identifier: Apache-2.0
"""Core parameters, contract constants and every derived integer width (SPEC.md, sections 1 and 2)."""

from dataclasses import dataclass
from functools import lru_cache

from ..errors import LirsError

# Contract constants: fixed for every parameter set, shared by reference/, hls/ and rtl/.
ANGLE_W = 24        # binary angles: 2^24 per turn in every record field and register
Z_W = 28            # CORDIC angle accumulator: ANGLE_W + 4 guard bits
CORDIC_W = 32       # CORDIC x/y data path, signed
CORDIC_ITERS = 24
NORM_BITS = 29      # normalised CORDIC inputs satisfy -2^29 <= v < 2^29
LINE_W = 20         # separation-line coefficients C, S: signed, |C|, |S| < 2^19
CENT_FRAC = 16      # centroid fraction bits
Q_FRAC = 16         # thresholds are fractions scaled by 2^16

# round(atan(2^-i) / (2 pi) * 2^28): the CORDIC angle table in Z_W units.
ATAN_Z = (33554432, 19808338, 10466182, 5312797, 2666708, 1334654, 667490, 333765,
          166885, 83443, 41722, 20861, 10430, 5215, 2608, 1304,
          652, 326, 163, 81, 41, 20, 10, 5)
# round(K * 2^16), K = prod_i sqrt(1 + 2^-2i) over the CORDIC_ITERS iterations: the vectoring gain.
CORDIC_KQ = 107922


def clog2(n):
    """Bits needed to index 0..n-1 (as Verilog's $clog2)."""
    return max(1, (n - 1).bit_length())


def bitlen(n):
    """Bits of a non-negative integer (bitlen(0) = 0)."""
    return n.bit_length()


def _moment_widths():
    """MW(p,q) = (p+1) XW + (q+1) YW + 1 for p + q <= 3: m_pq < S_p(W) S_q(H) <= 2^((p+1)XW + (q+1)YW)."""
    def term(k, v):
        return v if k == 1 else f"{k} * {v}"
    return [(f"MW{p}{q}", f"{term(p + 1, 'XW')} + {term(q + 1, 'YW')} + 1") for p in range(4) for q in range(4 - p)]


# SPEC section 2, the one source of every derived width: name -> expression of the parameters and the
# contract constants, in the order they may refer to each other. Python evaluates it (Params), and
# python -m lirs.fixed.gen_layout writes it into rtl/lirs_widths.vh and hls/lirs_widths.h.
WIDTHS = [
    ("XW", "clog2(MAX_W)"),                              # x < 2^XW
    ("YW", "clog2(MAX_H)"),                              # y < 2^YW
    ("RW", "bitlen(MAX_RUNS)"),                          # run counts 0..MAX_RUNS
    ("NW", "XW + YW + 1"),                               # N = m00 <= MAX_W * MAX_H <= 2^(XW+YW)
    *_moment_widths(),
    ("SW0", "XW + 1"), ("SW1", "2 * XW + 1"), ("SW2", "3 * XW + 1"), ("SW3", "4 * XW + 1"),   # row sums s_p
    ("M2_W", "NW + max(MW20, MW11, MW02) + 2"),          # A, B, C, T signed: products < 2^(NW+MW), T adds a bit
    ("M3_W", "2 * NW + max(MW30, MW21, MW12, MW03) + 5"),  # Re, Im signed: coefficients sum to 14
    ("D_W", "NW + LINE_W - 1"),                          # D = S N
    ("K_W", "LINE_W + max(NW + YW, MW10) + 1"),          # K_y signed: |S m10| + |C| N MAX_H
    ("Q_W", "LINE_W + max(XW, YW) + 1"),                 # q_y signed: |K/D| <= MAX_W + 2^19 MAX_H
    ("DIR_W", "NW + max(MW10, MW01) + 2"),               # dx, dy signed: N X_s, N_s m10 < 2^(NW+MW10)
    ("CENT_W", "max(XW, YW) + CENT_FRAC"),               # xc < MAX_W 2^16
]
CONSTANTS = {"ANGLE_W": ANGLE_W, "Z_W": Z_W, "CORDIC_W": CORDIC_W, "CORDIC_ITERS": CORDIC_ITERS,
             "NORM_BITS": NORM_BITS, "LINE_W": LINE_W, "CENT_FRAC": CENT_FRAC, "Q_FRAC": Q_FRAC}


@dataclass(frozen=True)
class Params:
    MAX_W: int = 2048
    MAX_H: int = 2048
    MAX_RUNS: int = 4096
    N_LINES: int = 2
    MAX_PARTS: int = 16
    REMC: int = 0               # 1: the REMC correction (SPEC 4.10); hls/: LIRS_REMC, rtl/: parameter REMC

    def __post_init__(self):
        # The same checks run at elaboration in rtl/ and as static_asserts in hls/.
        for name, lo, hi in RANGES:
            if not lo <= getattr(self, name) <= hi:
                raise LirsError(f"{name} = {getattr(self, name)} must lie in {lo}..{hi}")
        if self.REMC not in (0, 1):
            raise LirsError(f"REMC = {self.REMC} must be 0 or 1")

    def has(self, option):
        """Whether this build has an optional part of the core (layout.OPTIONAL)."""
        return bool(getattr(self, option.upper()))

    def widths(self):
        """Every width of SPEC section 2, by name."""
        return _widths(self.MAX_W, self.MAX_H, self.MAX_RUNS)

    def __getattr__(self, name):                         # p.NW, p.M2_W, ...: the table's widths
        if name.isupper():
            w = self.widths()
            if name in w:
                return w[name]
        raise AttributeError(name)

    def MW(self, p, q):
        return getattr(self, f"MW{p}{q}")

    def SW(self, p):
        return getattr(self, f"SW{p}")


@lru_cache(maxsize=None)
def _widths(max_w, max_h, max_runs):
    env = {"clog2": clog2, "bitlen": bitlen, "max": max, **CONSTANTS, "MAX_W": max_w, "MAX_H": max_h,
           "MAX_RUNS": max_runs}
    out = {}
    for name, expr in WIDTHS:                            # table order: a width may use the ones before it
        out[name] = env[name] = eval(expr, {"__builtins__": {}}, env)
    return out


# Parameter ranges (SPEC section 1), checked at elaboration in rtl/ and by static_assert in hls/.
RANGES = [("MAX_W", 16, 4096), ("MAX_H", 16, 4096), ("MAX_RUNS", 2, 65535), ("N_LINES", 1, 8),
          ("MAX_PARTS", 1, 255)]
# The largest parameter set: the post-frame program is sized for it, so one program serves every set.
LARGEST = {name: hi for name, _, hi in RANGES}


def check_width(name, value, width, signed=False):
    """Raise if value does not fit its stated width (the model runs with every check on)."""
    lo, hi = (-(1 << (width - 1)), (1 << (width - 1)) - 1) if signed else (0, (1 << width) - 1)
    if not lo <= value <= hi:
        raise AssertionError(f"{name} = {value} exceeds its {'signed' if signed else 'unsigned'} width {width}")
    return value
