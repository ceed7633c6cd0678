# SPDX-License-Identifier: Apache-2.0
"""REMC in fixed point (SPEC.md section 4.10): the LIRS stages in corrected coordinates, from moments.

The correction u' = (a11 u + a12 v + a13) / w, v' = (a21 u + a22 v + a23) / w, w = a31 u + a32 v + 1,
weighs each pixel by its corrected area det(A) / w^3. About a pixel p near the centroid, with x = (u, v) - p,
e = g.x (g = (a31, a32) / w(p)) and L the Jacobian of the map at p:

    u' - u'(p) = (L x)_1 / (1 + e),  weight ~ (1 + e)^-3,

so a corrected sum of x^p y^q (1 + e)^-(3+p+q) is a series in raw moments about p. remc_weight keeps it
to second order in e (raw moments up to order p + q + 2); over one part e stays of order 1e-2. The
stages: remc_origin (p, w(p), the map at p), remc_local (moments about p, scaled to |x| < 1),
remc_weight, remc_axis, remc_line (the corrected line's preimage, a line of raw pixels), remc_split
(the sides of every candidate line), remc_direction and remc_centroid. Python ints throughout.
"""

from math import comb

import numpy as np

from .cordic import shift, vector_z, z_to_angle
from .layout import REGS
from .params import CENT_FRAC, LINE_W, Q_FRAC, check_width
from .stream import faulhaber

# register formats (SPEC 6.1): signed 32-bit coefficients with these fraction bits
LIN_FRAC = 28          # a11, a12, a21, a22 in [-8, 8)
OFF_FRAC = 12          # a13, a23 in [-2^19, 2^19) pixels
PERSP_FRAC = 40        # a31, a32 in [-2^-9, 2^-9) per pixel
FRAC = {"A11": LIN_FRAC, "A12": LIN_FRAC, "A13": OFF_FRAC, "A21": LIN_FRAC, "A22": LIN_FRAC, "A23": OFF_FRAC,
        "A31": PERSP_FRAC, "A32": PERSP_FRAC}
COEFFS = tuple(FRAC)
IDENTITY = {k: REGS["REMC_" + k][2] for k in COEFFS}       # the registers' reset values: REMC off
MOM_FRAC = 32          # scaled moments: fraction bits of mu^_pq = mu_pq / 2^(s (p + q))
G_FRAC = 32            # fraction bits of g^ = g 2^s
K_BITS = 32            # the corrected second moments and the direction vector before L
L_BITS = 30            # the Jacobian L, normalised
N_BITS = 24            # the line normal pulled back through L
W_MIN = 1 << (PERSP_FRAC - 2)      # w(p) >= 1/4
G_MAX = 1 << (G_FRAC - 3)          # |g^_1| + |g^_2| <= 1/8: |e| <= 1/8 over the part
ORDER = 4              # the part's raw moments the series needs
# what the post-frame program (rtl/post/post_frame.lst) takes from here
CONSTANTS = ("LIN_FRAC", "OFF_FRAC", "PERSP_FRAC", "MOM_FRAC", "G_FRAC", "K_BITS", "L_BITS", "N_BITS", "W_MIN",
             "G_MAX")


def widths(p):
    """SPEC 4.10's widths (signed): the moments about p, their scaled form, g^, the weights, the line."""
    xy = max(p.XW, p.YW)
    w0 = max(PERSP_FRAC + 1, 33 + xy)                # w(p) 2^40 < 2^40 + 2 * 2^31 2^xy (unsigned)
    nu = max(32 + xy, LIN_FRAC + 19) + 2             # |A x + a_3| 2^28 < 2 * 2^31 2^xy + 2^47
    return {"W0_W": w0, "NU_W": nu,
            "LT_W": max(31 + w0, nu + 30) + 2,       # |a11 W0 - NU a31| < 2^31 2^W0_W + 2^(NU_W - 1) 2^31
            "MU_W": p.NW + ORDER * xy + 1,           # |mu_pq| < N 2^(p XW + q YW)
            "MUS_W": p.NW + MOM_FRAC + 1,            # |mu^_pq| <= N 2^MOM_FRAC (|x| < 2^s)
            "G_W": G_FRAC - 1,                       # |g^| <= 2^(G_FRAC - 3)
            "WT_W": p.NW + MOM_FRAC + 2,             # |W| < |mu^| (1 + 5/8 + 15/64) + 3
            "GA_W": LINE_W + xy + 3}                 # |ga| < 2^19 (|pu| + |pv| + the centroid's offset)


def signed32(v):
    v &= 0xFFFFFFFF
    return v - (1 << 32) if v >> 31 else v


def matrix(regs):
    """The coefficient registers as signed integers, or None for the identity (REMC off)."""
    a = {k: signed32(regs["REMC_" + k]) for k in COEFFS}
    return None if a == IDENTITY else a


def segment_moments(y, lo, hi, order):
    """Raw moments m_pq (p + q <= order) of the pixels [lo, hi] of line y, summed over all segments
    (empty when hi < lo); exact Python ints."""
    y, lo, hi = (np.asarray(v, dtype=object) for v in (y, lo, hi))
    keep = hi >= lo
    y, lo, hi = y[keep], lo[keep], hi[keep]
    s = [f1 - f0 for f0, f1 in zip(faulhaber(lo - 1, order), faulhaber(hi, order))]
    return {(p, q): int(np.dot(s[p], y ** q)) if len(y) else 0
            for p in range(order + 1) for q in range(order + 1 - p)}


def remc_origin(a, xc, yc):
    """p = the pixel nearest the centroid; W0 = w(p) 2^40, the numerators NU, NV = (A x + a_3) 2^28 at p,
    and Lt = w(p)^2 L 2^68 (the Jacobian up to a positive factor), or None when w(p) < 1/4."""
    half = 1 << (CENT_FRAC - 1)
    pu, pv = (xc + half) >> CENT_FRAC, (yc + half) >> CENT_FRAC
    w0 = (1 << PERSP_FRAC) + a["A31"] * pu + a["A32"] * pv
    if w0 < W_MIN:
        return None
    nu = a["A11"] * pu + a["A12"] * pv + (a["A13"] << (LIN_FRAC - OFF_FRAC))
    nv = a["A21"] * pu + a["A22"] * pv + (a["A23"] << (LIN_FRAC - OFF_FRAC))
    lt = [[a["A11"] * w0 - nu * a["A31"], a["A12"] * w0 - nu * a["A32"]],
          [a["A21"] * w0 - nv * a["A31"], a["A22"] * w0 - nv * a["A32"]]]
    return {"pu": pu, "pv": pv, "W0": w0, "NU": nu, "NV": nv, "Lt": lt}


def remc_scale(org, bbox):
    """s: |x|, |y| < 2^s over the part's pixels."""
    xmin, xmax, ymin, ymax = bbox
    pu, pv = org["pu"], org["pv"]
    return max(pu - xmin, xmax - pu, pv - ymin, ymax - pv).bit_length()


def remc_local(m, org, s, order, wd):
    """Moments about p, exact (binomial expansion of the raw ones), then scaled by 2^(MOM_FRAC - s(p+q)):
    mu^_pq, |mu^_pq| <= N 2^MOM_FRAC."""
    pu, pv = org["pu"], org["pv"]
    out = {}
    for p in range(order + 1):
        for q in range(order + 1 - p):
            mu = sum(comb(p, i) * comb(q, j) * (-pu) ** (p - i) * (-pv) ** (q - j) * m[(i, j)]
                     for i in range(p + 1) for j in range(q + 1))
            out[(p, q)] = (mu << MOM_FRAC) >> (s * (p + q))
            check_width("mu", mu, wd["MU_W"], signed=True)
            check_width("mu^", out[(p, q)], wd["MUS_W"], signed=True)
    return out


def remc_gain(a, org, s):
    """g^ = (a31, a32) 2^s / w(p) in 2^-G_FRAC units, or None beyond the series' range."""
    g = [(a[k] << (G_FRAC + s)) // org["W0"] for k in ("A31", "A32")]
    return g if abs(g[0]) + abs(g[1]) <= G_MAX else None


def remc_weight(mu, g, p, q):
    """sum x^p y^q (1 + e)^-(3+p+q) to second order in e, in mu^ units (p + q + 2 <= the moments' order)."""
    k = 3 + p + q
    g1, g2 = g
    t1 = (g1 * mu[(p + 1, q)] + g2 * mu[(p, q + 1)]) >> G_FRAC
    gg = [(g1 * g1) >> G_FRAC, (g1 * g2) >> G_FRAC, (g2 * g2) >> G_FRAC]
    t2 = (gg[0] * mu[(p + 2, q)] + 2 * gg[1] * mu[(p + 1, q + 1)] + gg[2] * mu[(p, q + 2)]) >> G_FRAC
    return mu[(p, q)] - k * t1 + (k * (k + 1) // 2) * t2


def norm_to(values, ref, bits):
    """Scale by the power of two that brings ref (> 0) to bitlen `bits`."""
    k = ref.bit_length() - bits
    return [shift(v, k) for v in values]


def remc_axis(mu, g, org, wd):
    """Corrected central second moments S = L K L^T up to a positive factor, as central_moments' A, B, C, T
    (K = M0 M2 - m1 m1^T in the scaled local frame); also M0, m1 and the normalised L."""
    m0 = remc_weight(mu, g, 0, 0)
    m1 = [remc_weight(mu, g, 1, 0), remc_weight(mu, g, 0, 1)]
    m2 = [remc_weight(mu, g, 2, 0), remc_weight(mu, g, 1, 1), remc_weight(mu, g, 0, 2)]
    for v in [m0, *m1, *m2]:
        check_width("W", v, wd["WT_W"], signed=True)
    kxx, kxy, kyy = m0 * m2[0] - m1[0] ** 2, m0 * m2[1] - m1[0] * m1[1], m0 * m2[2] - m1[1] ** 2
    kxx, kxy, kyy = norm_to([kxx, kxy, kyy], max(kxx + kyy, 1), K_BITS)
    lt = org["Lt"]
    l11, l12, l21, l22 = norm_to([lt[0][0], lt[0][1], lt[1][0], lt[1][1]],
                                 max(abs(v) for row in lt for v in row), L_BITS)
    # Y = L K, S = Y L^T
    y11, y12 = l11 * kxx + l12 * kxy, l11 * kxy + l12 * kyy
    y21, y22 = l21 * kxx + l22 * kxy, l21 * kxy + l22 * kyy
    sxx, sxy, syy = y11 * l11 + y12 * l12, y11 * l21 + y12 * l22, y21 * l21 + y22 * l22
    # rounding can leave S a hair off positive semidefinite: T bounds |A - C| and 2|B| all the same
    t = max(sxx + syy, abs(sxx - syy), 2 * abs(sxy))
    return {"M0": m0, "m1": m1, "L": (l11, l12, l21, l22), "K": (kxx, kxy, kyy),
            "A": sxx, "B": sxy, "C": syy, "T": t}


def remc_line(line, ax, g, org, s, wd):
    """The preimage of the corrected line through the corrected centroid with normal (S, C), as a raw
    pixel line G(u, v) = al u + be v + ga: the line's P side (F > 0) is G < 0, its pixels on G = 0 go to Q."""
    l11, l12, l21, l22 = ax["L"]
    c, sn = line["C"], line["S"]
    tx, ty = l11 * sn + l21 * c, l12 * sn + l22 * c
    nx, ny = norm_to([tx, ty], max(abs(tx), abs(ty), 1), N_BITS)
    m0, (m1x, m1y) = ax["M0"], ax["m1"]
    k = nx * m1x + ny * m1y
    al = (m0 * nx << G_FRAC) - k * g[0]
    be = (m0 * ny << G_FRAC) - k * g[1]
    ga = -(k << (G_FRAC + s)) - al * org["pu"] - be * org["pv"]
    t = max(abs(al), abs(be), 1).bit_length() - (LINE_W - 1)
    al, be, ga = al >> t, be >> t, ga >> t
    if al == 0:                    # a horizontal line is tilted by one LSB so it crosses every row
        al = 1
    check_width("ga", ga, wd["GA_W"], signed=True)
    return {"al": al, "be": be, "ga": ga}


def split_runs(table, ln):
    """Per run, the pixels with G < 0 (side P): [lo, hi], empty when hi < lo."""
    y, a, b = (np.asarray(v, dtype=object) for v in table)
    al, be, ga = ln["al"], ln["be"], ln["ga"]
    k = -(be * y + ga)                 # G < 0  <=>  al u < k
    if al > 0:                         # u < k / al  <=>  u <= ceil(k / al) - 1
        hi = -((-k) // al) - 1
        return y, a, np.minimum(b, hi)
    lo = k // al + 1                   # al < 0: u > k / al
    return y, np.maximum(a, lo), b


def remc_sides(table, ln, m, org, s, g, wd):
    """Corrected area M_s and first moments m1_s of both sides of one line, and their pixel counts."""
    y, lo, hi = split_runs(table, ln)
    mp = segment_moments(y, lo, hi, 3)
    mq = {key: m[key] - v for key, v in mp.items()}
    out = {}
    for name, side in (("P", mp), ("Q", mq)):
        mu = remc_local(side, org, s, 3, wd)
        out["N" + name] = side[(0, 0)]
        out["M" + name] = remc_weight(mu, g, 0, 0)
        out["m1" + name] = [remc_weight(mu, g, 1, 0), remc_weight(mu, g, 0, 1)]
        for v in [out["M" + name], *out["m1" + name]]:
            check_width("W", v, wd["WT_W"], signed=True)
    return out


def remc_choose(sides, eq_thr):
    """First candidate (1-based; 0 = none) whose sides both hold pixels and whose corrected areas differ
    by more than EQ_THR of their sum."""
    for i, sd in enumerate(sides):
        mp, mq = sd["MP"], sd["MQ"]
        if min(sd["NP"], sd["NQ"]) >= 1 and (abs(mp - mq) << Q_FRAC) > eq_thr * (mp + mq):
            return i + 1
    return 0


def remc_direction(sd, ax):
    """Screen vector (dx, dy) = L (m1_s M0 - m1 M_s), y flipped: from the corrected centroid to the smaller
    side's, times M0 M_s (both > 0); the smaller side by corrected area."""
    small = "Q" if sd["MQ"] < sd["MP"] else "P"
    ms, (sx, sy) = sd["M" + small], sd["m1" + small]
    m0, (m1x, m1y) = ax["M0"], ax["m1"]
    dx, dy = sx * m0 - m1x * ms, sy * m0 - m1y * ms
    dx, dy = norm_to([dx, dy], max(abs(dx), abs(dy), 1), K_BITS)
    l11, l12, l21, l22 = ax["L"]
    dx, dy = l11 * dx + l12 * dy, -(l21 * dx + l22 * dy)                 # screen y points up
    z = vector_z(dx, dy)
    large = sd["NP"] if small == "Q" else sd["NQ"]
    return {"dx": dx, "dy": dy, "z": z, "angle": z_to_angle(z), "area_small": sd["N" + small],
            "area_large": large}


def remc_centroid(ax, org, s, p):
    """The corrected centroid u'(p) + 2^s L m1 / M0 with CENT_FRAC fraction bits (floor), clamped to
    [0, 2^CENT_W)."""
    w0, m0 = org["W0"], ax["M0"]
    lt = org["Lt"]
    d = [(v << (s + CENT_FRAC)) // m0 for v in ax["m1"]]                   # 2^s m1 / M0 in 2^-16 px
    out = []
    for num, row in ((org["NU"], lt[0]), (org["NV"], lt[1])):
        # u'(p) = NU 2^-28 / (W0 2^-40); L = Lt 2^12 / W0^2
        c = (num << (PERSP_FRAC - LIN_FRAC + CENT_FRAC)) // w0 + ((row[0] * d[0] + row[1] * d[1]) << 12) // (w0 * w0)
        out.append(min(max(c, 0), (1 << p.CENT_W) - 1))
    return out


def remc_part(a, table, bbox, xc, yc, p):
    """A part's correction: origin, scale, gain, its moments up to ORDER and the corrected second
    moments; None when the part lies beyond the correction's range (remc_range)."""
    wd = widths(p)
    org = remc_origin(a, xc, yc)
    if org is None:
        return None
    s = remc_scale(org, bbox)
    g = remc_gain(a, org, s)
    if g is None:
        return None
    m = segment_moments(*table, ORDER)
    mu = remc_local(m, org, s, ORDER, wd)
    return {"org": org, "s": s, "g": g, "m": m, "mu": mu, "axis": remc_axis(mu, g, org, wd), "widths": wd}
