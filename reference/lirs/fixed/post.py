# SPDX-License-Identifier: Apache-2.0
"""The post-frame stage (SPEC.md section 4): one part at a time, from its runs in the line table.

Stages, in the order the hardware runs them: central_moments, centroid, axis_angle, line_setup,
table_walk (centrosymmetry overlap and run_split of every candidate line), direction, c21, result_pack.
Python ints throughout; numpy int64 only where SPEC.md proves the widths fit (per-run split terms).
"""

from dataclasses import dataclass

import numpy as np

from . import remc
from .cordic import cordic_rotate, cordic_vector, normalize, vector_z, z_to_angle, z_to_axis
from .layout import FIELDS, FLAGS, RECORD_WORDS
from .params import ANGLE_W, CENT_FRAC, CORDIC_KQ, Q_FRAC, Z_W, check_width

TURN = 1 << ANGLE_W


@dataclass
class Result:
    """One part's record (fields and packed words) and every intermediate value, by stage."""
    fields: dict
    words: list
    inter: dict


def central_moments(m, p):
    """Scaled central moments, exact: A = N^2 mu20, B = N^2 mu11, C = N^2 mu02; Re + i Im = N^2 c21."""
    n, m10, m01 = m["m00"], m["m10"], m["m01"]
    a = n * m["m20"] - m10 * m10
    b = n * m["m11"] - m10 * m01
    c = n * m["m02"] - m01 * m01
    s2 = m10 * m10 + m01 * m01
    re = n * n * (m["m30"] + m["m12"]) - n * (3 * m10 * m["m20"] + 2 * m01 * m["m11"] + m10 * m["m02"]) + 2 * m10 * s2
    im = n * n * (m["m21"] + m["m03"]) - n * (2 * m10 * m["m11"] + m01 * m["m20"] + 3 * m01 * m["m02"]) + 2 * m01 * s2
    out = {"A": a, "B": b, "C": c, "T": a + c, "Re": re, "Im": im}
    for k, v in out.items():
        check_width(k, v, p.M2_W if k in "ABCT" else p.M3_W, signed=True)
    return out


def centroid(m, p):
    """Centroid rounded half up to CENT_FRAC bits, and the doubled centre of the symmetry grid."""
    n = m["m00"]
    xc = ((m["m10"] << (CENT_FRAC + 1)) + n) // (2 * n)
    yc = ((m["m01"] << (CENT_FRAC + 1)) + n) // (2 * n)
    half = 1 << (CENT_FRAC - 2)
    out = {"xc": xc, "yc": yc, "cx2": (xc + half) >> (CENT_FRAC - 1), "cy2": (yc + half) >> (CENT_FRAC - 1)}
    check_width("xc", xc, p.CENT_W)
    check_width("yc", yc, p.CENT_W)
    return out


def axis_angle(cm, iso_thr):
    """Axis theta = 1/2 atan2(-2B, A - C) (screen convention) and the isotropy test."""
    (a, b, t), k = normalize([cm["A"] - cm["C"], -2 * cm["B"], cm["T"]], cm["T"])
    z2, mag = cordic_vector(a, b)
    iso = (mag << Q_FRAC) <= iso_thr * ((t * CORDIC_KQ) >> 16)
    return {"shift": k, "a": a, "b": b, "t": t, "z2": z2, "mag": mag, "axis": z_to_axis(z2), "isotropic": iso}


def line_setup(axis, alpha, n_lines, n):
    """Candidate lines at axis + i*alpha, i = 1..n_lines: (phi, C, S, D) with S >= 1 and D = S*N."""
    lines = []
    for i in range(1, n_lines + 1):
        phi = (axis + i * alpha) % TURN
        c, s = cordic_rotate(phi << (Z_W - ANGLE_W))
        if s < 0:                   # the same line; only the side names swap
            c, s = -c, -s
        if s == 0:                  # tilt a horizontal line by one LSB so it crosses every row
            s = 1
        lines.append({"phi": phi, "C": c, "S": s, "D": s * n})
    return lines


def overlap(table, cx2, cy2):
    """Centrosymmetry: part pixels p of the table whose mirror (cx2 - x, cy2 - y) is a part pixel too."""
    y, a, b = table
    if len(y) == 0:
        return 0
    x0, x1, y0, y1 = int(a.min()), int(b.max()), int(y.min()), int(y.max())
    w, h = x1 - x0 + 1, y1 - y0 + 1
    d = np.zeros((h, w + 1), dtype=np.int32)
    np.add.at(d, (y - y0, a - x0), 1)
    np.add.at(d, (y - y0, b - x0 + 1), -1)
    mask = np.cumsum(d, axis=1)[:, :w] > 0
    # mirror of bbox index (i, j) is (cy2 - 2 y0 - i, cx2 - 2 x0 - j): the flipped mask shifted by (sy, sx)
    flip = mask[::-1, ::-1]
    sy, sx = cy2 - y0 - y1, cx2 - x0 - x1
    ys, yd = (slice(0, h - sy), slice(sy, h)) if sy >= 0 else (slice(-sy, h), slice(0, h + sy))
    xs, xd = (slice(0, w - sx), slice(sx, w)) if sx >= 0 else (slice(-sx, w), slice(0, w + sx))
    return int(np.count_nonzero(mask[yd, xd] & flip[ys, xs]))


def run_split(table, line, m, per_row_height=None):
    """Sign split of every run by F(x, y) = K_y - D x, K_y = S m10 + C (m01 - N y): sums of P (F > 0), Q (F < 0).

    Closed form per run [a, b] with q = floor(K_y / D), r = K_y - q D: P = [a, min(b, q - (r == 0))],
    Q = [max(a, q + 1), b]. With per_row_height, also return the per-line sums (the hardware's order).
    """
    y, a, b = table
    n, c, s, d = m["m00"], line["C"], line["S"], line["D"]
    k = s * m["m10"] + c * (m["m01"] - n * y)           # |K| < 2^(K_W - 1) <= 2^61: int64 is exact
    q = k // d
    r = k - q * d
    p_hi = np.minimum(b, q - (r == 0))
    n_p = np.maximum(p_hi - a + 1, 0)
    q_lo = np.maximum(a, q + 1)
    n_q = np.maximum(b - q_lo + 1, 0)
    x_p = (a + p_hi) * n_p // 2
    x_q = (q_lo + b) * n_q // 2
    terms = {"NP": n_p, "XP": x_p, "YP": y * n_p, "NQ": n_q, "XQ": x_q, "YQ": y * n_q}
    sums = {key: int(v.sum()) for key, v in terms.items()}
    if per_row_height is None:
        return sums
    rows = {}
    for key, v in terms.items():
        rows[key] = np.zeros(per_row_height, dtype=np.int64)
        np.add.at(rows[key], y, v)
    return sums, rows


def choose_line(splits, n, eq_thr):
    """First candidate whose sides both exist and differ by more than EQ_THR * N (1-based; 0 = none)."""
    for i, sp in enumerate(splits):
        if min(sp["NP"], sp["NQ"]) >= 1 and (abs(sp["NP"] - sp["NQ"]) << Q_FRAC) > eq_thr * n:
            return i + 1
    return 0


def direction(sp, m, p):
    """Screen angle of the vector from the centroid to the smaller side's centroid, times N * N_s."""
    small = "Q" if sp["NQ"] < sp["NP"] else "P"
    ns, xs, ys = sp["N" + small], sp["X" + small], sp["Y" + small]
    n = m["m00"]
    dx = n * xs - ns * m["m10"]
    dy = ns * m["m01"] - n * ys                          # screen y points up
    check_width("dx", dx, p.DIR_W, signed=True)
    check_width("dy", dy, p.DIR_W, signed=True)
    large = sp["NP"] if small == "Q" else sp["NQ"]
    z = vector_z(dx, dy)
    return {"dx": dx, "dy": dy, "z": z, "angle": z_to_angle(z), "area_small": ns, "area_large": large}


def c21(cm):
    """Screen angle of c21 = (mu30 + mu12) + i (mu21 + mu03): the image y flip conjugates it."""
    return z_to_angle(vector_z(cm["Re"], -cm["Im"]))


def result_pack(fields):
    """Pack the record fields into RECORD_WORDS 32-bit words (layout.toml)."""
    value = 0
    for name, (word, lsb, width) in FIELDS.items():
        v = fields[name]
        if not 0 <= v < (1 << width):
            raise AssertionError(f"record field {name} = {v} does not fit {width} bits")
        value |= v << (32 * word + lsb)
    return [(value >> (32 * i)) & 0xFFFFFFFF for i in range(RECORD_WORDS)]


def unpack(words):
    value = sum(w << (32 * i) for i, w in enumerate(words))
    return {name: (value >> (32 * word + lsb)) & ((1 << width) - 1) for name, (word, lsb, width) in FIELDS.items()}


def post_frame(pd, p, per_row=False):
    """Run the post-frame stage on one part (lirs.fixed.parts.PartData); per_row adds the per-line split
    sums to inter."""
    regs, flags = pd.regs, set(pd.flags)
    m = pd.moments()
    for name, v in m.items():
        check_width(name, v, p.MW(int(name[1]), int(name[2])))
    n = m["m00"]
    full = pd.cut
    table = pd.runs
    f = dict.fromkeys(FIELDS, 0)
    f.update(m)
    f.update(frame_id=pd.frame_id, width=pd.width, height=pd.height, n_runs=len(table[0]), part=pd.index,
             parts=pd.count, specks=pd.specks, parts_dropped=pd.dropped)
    inter = {"moments": m, "row_sums": pd.row_sums(), "table": table}
    if n < regs["MIN_AREA"]:
        flags.add("too_small")
    if n == 0:
        flags.add("empty")
    else:
        f["xmin"], f["xmax"], f["ymin"], f["ymax"] = pd.bbox()
        if f["xmin"] == 0 or f["ymin"] == 0 or f["xmax"] == pd.width - 1 or f["ymax"] == pd.height - 1:
            flags.add("border")
        cm = central_moments(m, p)
        ce = centroid(m, p)
        a = remc.matrix(regs) if p.REMC else None
        rm = remc.remc_part(a, table, pd.bbox(), ce["xc"], ce["yc"], p) if a else None
        if a and not rm:
            flags.add("remc_range")
        ax = axis_angle(rm["axis"] if rm else cm, regs["ISO_THR"])
        n_lines = min(max(regs["ITER_LIMIT"], 1), p.N_LINES)
        lines = line_setup(ax["axis"], regs["ALPHA"], n_lines, n)
        inter.update(central=cm, centroid=ce, axis=ax, lines=lines, remc=rm)
        xc, yc = remc.remc_centroid(rm["axis"], rm["org"], rm["s"], p) if rm else (ce["xc"], ce["yc"])
        f.update(xc=xc, yc=yc, axis=ax["axis"], c21=c21(cm))
        if ax["isotropic"]:
            flags.add("isotropic")
        f["direction"], f["rotation"] = ax["axis"], (ax["axis"] - regs["REF_ANGLE"]) % (TURN >> 1)
        if not full:
            ov = overlap(table, ce["cx2"], ce["cy2"])
            if rm:
                wd = rm["widths"]
                rlines = [remc.remc_line(ln, rm["axis"], rm["g"], rm["org"], rm["s"], wd) for ln in lines]
                splits = [remc.remc_sides(table, rl, rm["m"], rm["org"], rm["s"], rm["g"], wd) for rl in rlines]
                used = remc.remc_choose(splits, regs["EQ_THR"])
                inter["remc_lines"] = rlines
            else:
                res = [run_split(table, ln, m, pd.height if per_row else None) for ln in lines]
                splits = [r[0] for r in res] if per_row else res
                if per_row:
                    inter["split_rows"] = [r[1] for r in res]
                used = choose_line(splits, n, regs["EQ_THR"])
            f.update(overlap=ov, n_used=used)
            inter.update(overlap=ov, splits=splits)
            centro = (ov << Q_FRAC) >= regs["CS_THR"] * n
            if centro:
                flags.add("centrosymmetric")
            if used:
                dr = remc.remc_direction(splits[used - 1], rm["axis"]) if rm else direction(splits[used - 1], m, p)
                inter["direction"] = dr
                f.update(area_small=dr["area_small"], area_large=dr["area_large"])
                if not centro:
                    f["direction"], f["rotation"] = dr["angle"], (dr["angle"] - regs["REF_ANGLE"]) % TURN
            elif not centro:
                flags.add("no_split")
    f["flags"] = sum(1 << FLAGS[name] for name in flags)
    return Result(f, result_pack(f), inter)
