"""Core parameters, contract constants and every derived integer width (SPEC.md, sections 1 and 2)."""

from dataclasses import dataclass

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


@dataclass(frozen=True)
class Params:
    MAX_W: int = 2048
    MAX_H: int = 2048
    MAX_RUNS: int = 4096
    N_LINES: int = 2

    def __post_init__(self):
        # The same checks run at elaboration in rtl/ and as static_asserts in hls/.
        if not (16 <= self.MAX_W <= 4096 and 16 <= self.MAX_H <= 4096):
            raise LirsError("MAX_W and MAX_H must lie in 16..4096")
        if not 2 <= self.MAX_RUNS <= 65535:
            raise LirsError("MAX_RUNS must lie in 2..65535")
        if not 1 <= self.N_LINES <= 8:
            raise LirsError("N_LINES must lie in 1..8")

    @property
    def XW(self):
        return clog2(self.MAX_W)

    @property
    def YW(self):
        return clog2(self.MAX_H)

    @property
    def RW(self):
        """Run-index width: counts 0..MAX_RUNS."""
        return self.MAX_RUNS.bit_length()

    @property
    def NW(self):
        """Pixel count N = m00 <= MAX_W * MAX_H."""
        return self.XW + self.YW + 1

    def MW(self, p, q):
        """Raw moment m_pq < MAX_W^(p+1) MAX_H^(q+1) / ((p+1)(q+1)) <= 2^((p+1)XW + (q+1)YW)."""
        return (p + 1) * self.XW + (q + 1) * self.YW + 1

    def SW(self, p):
        """Row sum s_p = sum of x^p over one line."""
        return (p + 1) * self.XW + 1

    @property
    def M2_W(self):
        """A, B, C (scaled central second moments) and T = A + C, signed."""
        return self.NW + max(self.MW(2, 0), self.MW(1, 1), self.MW(0, 2)) + 2

    @property
    def M3_W(self):
        """Re, Im (N^2 times the c21 components), signed."""
        return 2 * self.NW + max(self.MW(3, 0), self.MW(2, 1), self.MW(1, 2), self.MW(0, 3)) + 5

    @property
    def D_W(self):
        """D = S * N, unsigned."""
        return self.NW + LINE_W - 1

    @property
    def K_W(self):
        """K_y = S*m10 + C*(m01 - N*y), signed."""
        return LINE_W + max(self.NW + self.YW, self.MW(1, 0)) + 1

    @property
    def Q_W(self):
        """q_y = floor(K_y / D), signed: |q| <= 2^(LINE_W-1) * MAX_H + MAX_W."""
        return LINE_W + max(self.XW, self.YW) + 1

    @property
    def DIR_W(self):
        """Direction vector components N*X_s - N_s*m10, signed."""
        return self.NW + max(self.MW(1, 0), self.MW(0, 1)) + 2

    @property
    def CENT_W(self):
        return max(self.XW, self.YW) + CENT_FRAC

    def widths(self):
        """Every stated width, by name (used by the width checks and printed into SPEC tables)."""
        w = {"x": self.XW, "y": self.YW, "run_index": self.RW, "N": self.NW,
             "A,B,C,T": self.M2_W, "Re,Im": self.M3_W, "D": self.D_W, "K": self.K_W, "q": self.Q_W,
             "dir": self.DIR_W, "centroid": self.CENT_W}
        for p in range(4):
            w[f"s{p}"] = self.SW(p)
            for q in range(4 - p):
                w[f"m{p}{q}"] = self.MW(p, q)
        return w


def check_width(name, value, width, signed=False):
    """Raise if value does not fit its stated width (the model runs with every check on)."""
    lo, hi = (-(1 << (width - 1)), (1 << (width - 1)) - 1) if signed else (0, (1 << width) - 1)
    if not lo <= value <= hi:
        raise AssertionError(f"{name} = {value} exceeds its {'signed' if signed else 'unsigned'} width {width}")
    return value
