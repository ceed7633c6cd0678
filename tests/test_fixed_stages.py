# SPDX-License-Identifier: Apache-2.0
"""Stage by stage, the fixed model (SPEC sections 2-5) against independent expectations: exact rational
arithmetic (Fraction), per-pixel counts and math.atan2 / cos / sin."""

import math
from fractions import Fraction

import cv2
import numpy as np
import pytest

from lirs.errors import LirsError
from lirs.fixed import cordic, params, post
from lirs.fixed.core import Core, frame_beats
from lirs.fixed.layout import FLAGS, REGS
from lirs.fixed.params import ATAN_Z, Params, bitlen, check_width, clog2
from lirs.fixed.parts import part_label
from lirs.fixed.stream import FrameCtrl, binarize, default_regs, faulhaber, line_runs

P = Params()
TURN = 1 << 24
K_GAIN = math.prod(math.sqrt(1 + 2.0 ** (-2 * i)) for i in range(24))
HALF = Fraction(1, 2)


def round_half_up(v):
    return math.floor(Fraction(v) + HALF)


def deg(binary_angle, turn=TURN):
    return binary_angle * 360.0 / turn


def angle_err(a, b, period=360.0):
    return abs((a - b + period / 2) % period - period / 2)


def random_mask(rng, w=64, h=48):
    """A random part: an ellipse at a random angle with a random notch, so no symmetry."""
    m = np.zeros((h, w), np.uint8)
    c = (int(rng.integers(w // 3, 2 * w // 3)), int(rng.integers(h // 3, 2 * h // 3)))
    ax = (int(rng.integers(4, w // 3)), int(rng.integers(2, h // 3)))
    cv2.ellipse(m, c, ax, float(rng.uniform(0, 360)), 0, 360, 1, -1)
    cv2.circle(m, (c[0] + int(rng.integers(-ax[0], ax[0] + 1)), c[1]), int(rng.integers(1, 5)), 0, -1)
    m[int(rng.integers(0, h)), int(rng.integers(0, w))] = 1        # a lone pixel somewhere
    return m.astype(bool)


def pixels(mask, x0=0, y0=0):
    ys, xs = np.nonzero(mask)
    return [int(x) + x0 for x in xs], [int(y) + y0 for y in ys]


def raw_moments(xs, ys):
    """m_pq by definition, Python ints."""
    return {f"m{p}{q}": sum(x ** p * y ** q for x, y in zip(xs, ys)) for p in range(4) for q in range(4 - p)}


def runs_of(mask):
    """(y, xa, xb) of every run, by a plain scan of each line (stream order)."""
    out = []
    for y, row in enumerate(mask):
        x = 0
        while x < len(row):
            if row[x]:
                a = x
                while x + 1 < len(row) and row[x + 1]:
                    x += 1
                out.append((y, a, x))
            x += 1
    return tuple(np.array(c, dtype=np.int64) for c in zip(*out)) if out else tuple(np.zeros(0, np.int64) for _ in "yab")


def area(fd):
    """Part pixels of a closed frame: the lengths of its runs."""
    y, a, b = fd.runs
    return int((b - a + 1).sum())


def masks(seed, count, **kw):
    rng = np.random.default_rng(seed)
    return [random_mask(rng, **kw) for _ in range(count)]


# --- params (SPEC 1-2) ---------------------------------------------------------------------------------------

def test_default_widths_are_the_spec_table():
    params._widths.cache_clear()        # computed afresh, not from an earlier test's cache
    # SPEC section 2, "Defaults (2048 x 2048)"
    want = {"XW": 11, "YW": 11, "NW": 23, "MW00": 23, "MW10": 34, "MW01": 34, "MW20": 45, "MW11": 45, "MW02": 45,
            "MW30": 56, "MW21": 56, "MW12": 56, "MW03": 56, "M2_W": 70, "M3_W": 107, "D_W": 42, "K_W": 55,
            "Q_W": 32, "DIR_W": 59, "CENT_W": 27, "RW": 13, "SW0": 12, "SW1": 23, "SW2": 34, "SW3": 45}
    assert {k: getattr(P, k) for k in want} == want
    assert P.MW(3, 0) == 56 and P.SW(2) == 34
    # the widths of another parameter set follow the same formulas
    q = Params(MAX_W=640, MAX_H=480, MAX_RUNS=1024, N_LINES=2)
    assert (q.XW, q.YW, q.RW, q.NW, q.MW(1, 1), q.M2_W) == (10, 9, 11, 20, 39, 20 + 40 + 2)


def test_moment_width_formulas():
    table = dict(params._moment_widths())
    assert len(table) == 10
    # the text goes into the generated headers (rtl/lirs_widths.vh: "localparam MW10 = 2 * XW + YW + 1;")
    assert (table["MW00"], table["MW10"], table["MW21"]) == ("XW + YW + 1", "2 * XW + YW + 1", "3 * XW + 2 * YW + 1")
    for xw, yw in ((11, 11), (3, 7)):
        for p in range(4):
            for q in range(4 - p):
                assert eval(table[f"MW{p}{q}"], {"XW": xw, "YW": yw}) == (p + 1) * xw + (q + 1) * yw + 1


def test_clog2_and_bitlen():
    assert [clog2(n) for n in (1, 2, 3, 4, 5, 2048, 2049, 4096)] == [1, 1, 2, 2, 3, 11, 12, 12]
    assert [bitlen(n) for n in (0, 1, 2, 4095, 4096)] == [0, 1, 2, 12, 13]


@pytest.mark.parametrize("name,lo,hi", [("MAX_W", 16, 4096), ("MAX_H", 16, 4096), ("MAX_RUNS", 2, 65535),
                                        ("N_LINES", 1, 8)])
def test_parameter_ranges(name, lo, hi):
    Params(**{name: lo})
    Params(**{name: hi})
    for bad in (lo - 1, hi + 1):
        with pytest.raises(LirsError, match=name):
            Params(**{name: bad})


def test_unknown_width_is_an_attribute_error():
    for name in ("NOPE", "xw"):
        with pytest.raises(AttributeError, match=name):
            getattr(P, name)


def test_check_width_bounds():
    assert check_width("u", 255, 8) == 255 and check_width("u", 0, 8) == 0
    assert check_width("s", 127, 8, signed=True) == 127 and check_width("s", -128, 8, signed=True) == -128
    for v, signed in ((256, False), (-1, False), (128, True), (-129, True)):
        kind = "signed" if signed else "unsigned"
        with pytest.raises(AssertionError, match=f"^v = {v} exceeds its {kind} width 8$"):
            check_width("v", v, 8, signed)


# --- CORDIC (SPEC 5) -----------------------------------------------------------------------------------------

def test_normalize_is_a_floor_shift_to_29_bits():
    rng = np.random.default_rng(1)
    for _ in range(300):
        ref = int(rng.integers(1, 1 << 62)) >> int(rng.integers(0, 62))
        ref = max(ref, 1)
        vals = [ref, -ref, int(rng.integers(-ref, ref + 1))]
        out, k = cordic.normalize(vals, ref)
        assert k == ref.bit_length() - 29
        for v, o in zip(vals, out):
            assert o == math.floor(Fraction(v) / Fraction(2) ** k)
        assert 1 << 28 <= out[0] < 1 << 29


def test_cordic_vector_angle_and_magnitude():
    rng = np.random.default_rng(2)
    worst_z, worst_mag = 0.0, 0.0
    pts = [(1 << 28, 0), (0, 1 << 28), (-(1 << 28), 0), (0, -(1 << 28)), (-(1 << 28), -1), (-(1 << 28), 1)]
    pts += [tuple(int(v) for v in rng.integers(-(1 << 29), 1 << 29, 2)) for _ in range(400)]
    for x, y in pts:
        z, mag = cordic.cordic_vector(x, y)
        assert 0 <= z < 1 << 28
        worst_z = max(worst_z, angle_err(deg(z, 1 << 28), math.degrees(math.atan2(y, x))))
        worst_mag = max(worst_mag, abs(mag - K_GAIN * math.hypot(x, y)))
    assert worst_z < 4e-5           # measured 1.0e-5 degree
    assert worst_mag < 30           # measured 10.1 LSB
    assert cordic.cordic_vector(0, 0) == (0, 0)


def test_cordic_rotate_is_the_folded_line():
    worst = 0.0
    for z in list(range(0, 1 << 28, 98304 + 17)) + [0, 1 << 26, 1 << 27, 3 << 26, (1 << 28) - 1]:
        c, s = cordic.cordic_rotate(z)
        f = (z / (1 << 28) * 360.0 + 90.0) % 180.0 - 90.0          # the line angle folded into [-90, 90)
        worst = max(worst, abs(c - K_GAIN * 2 ** 18 * math.cos(math.radians(f))),
                    abs(s - K_GAIN * 2 ** 18 * math.sin(math.radians(f))))
    assert worst < 1.5              # measured 0.55 LSB


def spec_vector(x, y):
    """SPEC 5, cordic_vector, step by step."""
    if x == 0 and y == 0:
        return 0, 0
    z = 0
    if x < 0:
        x, y, z = -x, -y, 1 << 27
    for i, a in enumerate(ATAN_Z):
        if y >= 0:
            x, y, z = x + (y >> i), y - (x >> i), z + a
        else:
            x, y, z = x - (y >> i), y + (x >> i), z - a
    return z % (1 << 28), x


def spec_rotate(z):
    """SPEC 5, cordic_rotate, step by step."""
    z = z % (1 << 27)
    if z >= 1 << 26:
        z -= 1 << 27
    x, y = 1 << 28, 0
    for i, a in enumerate(ATAN_Z):
        if z >= 0:
            x, y, z = x - (y >> i), y + (x >> i), z - a
        else:
            x, y, z = x + (y >> i), y - (x >> i), z + a
    return (x + (1 << 9)) >> 10, (y + (1 << 9)) >> 10


def test_cordic_is_bit_exact_to_spec_section_5():
    # the contract is bit-exact (rtl/ and hls/ must match it), so here the expectation is SPEC 5's own text
    rng = np.random.default_rng(21)
    pts = [(1 << 28, 0), (0, 1 << 28), (0, -(1 << 28)), (-(1 << 28), 0), (5, 0), (0, 5), (0, -5), (-5, 0)]
    pts += [tuple(int(v) for v in rng.integers(-(1 << 29), 1 << 29, 2)) for _ in range(300)]
    pts += [tuple(int(v) for v in rng.integers(-40, 40, 2)) for _ in range(100)]
    for x, y in pts:
        assert cordic.cordic_vector(x, y) == spec_vector(x, y), (x, y)
    zs = [0, 1, 2, (1 << 26) - 1, 1 << 26, 1 << 27, (1 << 28) - 1] + [int(v) for v in rng.integers(0, 1 << 28, 400)]
    for z in zs:
        assert cordic.cordic_rotate(z) == spec_rotate(z), z


def test_angle_roundings_are_half_up():
    for z in list(range(0, 200)) + list(range((1 << 28) - 40, 1 << 28)):
        assert cordic.z_to_angle(z) == round_half_up(Fraction(z, 16)) % TURN
        assert cordic.z_to_axis(z) == round_half_up(Fraction(z, 32)) % (TURN >> 1)


# --- central_moments, centroid (SPEC 4.1, 4.2) ---------------------------------------------------------------

def test_central_moments_are_n2_times_the_exact_central_moments():
    for i, mask in enumerate(masks(3, 8, w=40, h=30)):
        # far from the origin of a large frame, so that every term of Re, Im matters
        xs, ys = pixels(mask, 1900 - 64 * i, 37 * i)
        n = len(xs)
        # exact: centred coordinates times N are integers, so mu_pq N^(p+q) is an integer sum
        u = [n * x - sum(xs) for x in xs]
        v = [n * y - sum(ys) for y in ys]

        def mu(p, q):                                   # = N^(p+q) mu_pq, mu_pq the central sum
            return sum(a ** p * b ** q for a, b in zip(u, v))

        cm = post.central_moments(raw_moments(xs, ys), P)
        # A = N mu20 = N^2 (mu20 / N), Re = N^2 (mu30 + mu12) = N^3 (mu30 + mu12) / N
        assert n * cm["A"] == mu(2, 0) and n * cm["B"] == mu(1, 1) and n * cm["C"] == mu(0, 2)
        assert cm["T"] == cm["A"] + cm["C"]
        assert n * cm["Re"] == mu(3, 0) + mu(1, 2) and n * cm["Im"] == mu(2, 1) + mu(0, 3)


def test_centroid_rounds_half_up():
    rng = np.random.default_rng(4)
    cases = [(1 << 17, 1, 3), (3, 1, 2), (2, 1, 1), (7, 3, 4), (1, 2047, 0), (1 << 22, (1 << 22) * 2047, 5)]
    cases += [(n, int(rng.integers(0, 2048 * n)), int(rng.integers(0, 2048 * n)))
              for n in (int(v) for v in rng.integers(1, 1 << 22, 300))]
    for n, m10, m01 in cases:
        ce = post.centroid({"m00": n, "m10": m10, "m01": m01}, P)
        assert ce["xc"] == round_half_up(Fraction(m10 << 16, n))
        assert ce["yc"] == round_half_up(Fraction(m01 << 16, n))
        assert ce["cx2"] == round_half_up(Fraction(2 * ce["xc"], 1 << 16))
        assert ce["cy2"] == round_half_up(Fraction(2 * ce["yc"], 1 << 16))


# --- axis_angle, line_setup (SPEC 4.3, 4.4) ------------------------------------------------------------------

def second_moments(rng):
    """Random A, B, C with B^2 <= A C (a valid inertia tensor) over the whole range of angles."""
    a, c = (int(v) for v in rng.integers(1, 1 << 60, 2))
    r = math.isqrt(a * c)
    return a, int(rng.integers(-r, r + 1)), c


def test_axis_angle_and_isotropy():
    rng = np.random.default_rng(5)
    worst = 0.0
    for _ in range(400):
        a, b, c = second_moments(rng)
        thr = int(rng.integers(0, 1 << 16))
        ax = post.axis_angle({"A": a, "B": b, "C": c, "T": a + c}, thr)
        assert 0 <= ax["axis"] < TURN >> 1
        worst = max(worst, angle_err(deg(ax["axis"]), 0.5 * math.degrees(math.atan2(-2 * b, a - c)), 180.0))
        aniso = math.hypot(a - c, 2 * b) / (a + c)
        if abs(aniso - thr / 65536) > 1e-4:
            assert ax["isotropic"] == (aniso <= thr / 65536)
    assert worst < 5e-5             # measured 1.5e-5 degree
    # exactly isotropic inertia: isotropic for any threshold, 0 included
    iso = post.axis_angle({"A": 5 << 40, "B": 0, "C": 5 << 40, "T": 10 << 40}, 0)
    assert iso["isotropic"] and iso["axis"] == 0
    # a line (anisotropy 1) is isotropic only for a threshold above 1
    line = {"A": 1 << 50, "B": 0, "C": 0, "T": 1 << 50}
    assert not post.axis_angle(line, 65535)["isotropic"] and post.axis_angle(line, 65600)["isotropic"]


def expected_line(phi):
    """(C, S) by SPEC 4.4 from cos and sin: K 2^18 (cos, sin) of the line, S >= 0, rounded."""
    f = math.radians((phi * 360.0 / TURN + 90.0) % 180.0 - 90.0)
    c, s = K_GAIN * 2 ** 18 * math.cos(f), K_GAIN * 2 ** 18 * math.sin(f)
    return (-c, -s) if s < 0 else (c, s)


def test_line_setup():
    rng = np.random.default_rng(6)
    worst = 0.0
    for _ in range(200):
        axis, alpha = int(rng.integers(0, TURN >> 1)), int(rng.integers(0, TURN))
        n_lines, n = int(rng.integers(1, 9)), int(rng.integers(1, 1 << 22))
        lines = post.line_setup(axis, alpha, n_lines, n)
        assert len(lines) == n_lines
        for i, ln in enumerate(lines, 1):
            assert ln["phi"] == (axis + i * alpha) % TURN
            assert ln["S"] >= 1 and ln["D"] == ln["S"] * n
            c, s = expected_line(ln["phi"])
            if s > 3:               # away from horizontal, where the sign of C is a rounding matter
                worst = max(worst, abs(ln["C"] - c), abs(ln["S"] - s))
    assert worst < 1.5              # measured 0.54 LSB
    # horizontal lines are tilted by one LSB and keep C > 0
    for phi in (0, TURN >> 1, TURN - 1):
        (ln,) = post.line_setup(phi, 0, 1, 10)
        assert ln["S"] == 1 and ln["D"] == 10 and abs(ln["C"] - K_GAIN * 2 ** 18) < 2
    (ln,) = post.line_setup(0, TURN >> 2, 1, 7)     # vertical
    assert abs(ln["C"]) <= 1 and abs(ln["S"] - K_GAIN * 2 ** 18) < 2 and ln["D"] == 7 * ln["S"]


# --- table_walk: overlap, run_split (SPEC 4.5) ---------------------------------------------------------------

def test_overlap_counts_mirrored_pixels():
    rng = np.random.default_rng(7)
    for mask in masks(8, 20):
        table = runs_of(mask)
        pix = set(zip(*pixels(mask)))
        xs, ys = pixels(mask)
        cx2, cy2 = round(2 * np.mean(xs)), round(2 * np.mean(ys))
        # centres of the bounding box (where the doubled centroid lies)
        box = [(int(rng.integers(2 * min(xs), 2 * max(xs) + 1)), int(rng.integers(2 * min(ys), 2 * max(ys) + 1)))
               for _ in range(3)]
        for mx, my in [(cx2, cy2), (cx2 + 1, cy2 - 1), (2 * min(xs), 2 * max(ys))] + box:
            want = sum((mx - x, my - y) in pix for x, y in pix)
            assert post.overlap(table, mx, my) == want
    assert post.overlap(runs_of(np.zeros((4, 4), bool)), 3, 3) == 0


def split_by_pixel(xs, ys, line, m):
    """NP, XP, YP, NQ, XQ, YQ by the sign of F(x, y) = S (m10 - N x) + C (m01 - N y) at every pixel."""
    n, c, s = m["m00"], line["C"], line["S"]
    out = dict.fromkeys(("NP", "XP", "YP", "NQ", "XQ", "YQ"), 0)
    for x, y in zip(xs, ys):
        f = s * (m["m10"] - n * x) + c * (m["m01"] - n * y)
        if f:
            side = "P" if f > 0 else "Q"
            out["N" + side] += 1
            out["X" + side] += x
            out["Y" + side] += y
    return out


def test_run_split_equals_the_per_pixel_sign():
    rng = np.random.default_rng(9)
    on_line = 0
    for mask in masks(10, 12) + [np.ones((9, 13), bool)]:
        table = runs_of(mask)
        xs, ys = pixels(mask)
        m = raw_moments(xs, ys)
        n = m["m00"]
        lines = [{"C": int(c), "S": int(s)} for c, s in rng.integers(-(1 << 19), 1 << 19, (3, 2))]
        lines += [{"C": 0, "S": 1}, {"C": 1, "S": 1}, {"C": -5, "S": 7}, {"C": 1 << 18, "S": 1}]
        for ln in lines:
            if ln["S"] < 1:
                ln["C"], ln["S"] = -ln["C"], max(1, -ln["S"])
            ln["D"] = ln["S"] * n
            want = split_by_pixel(xs, ys, ln, m)
            got, rows = post.run_split(table, ln, m, per_row_height=mask.shape[0])
            assert got == want == post.run_split(table, ln, m)
            assert all(v.dtype == np.int64 for v in rows.values())     # written to the vector files
            on_line += n - want["NP"] - want["NQ"]
            f = ln["S"] * (m["m10"] - n * np.array(xs)) + ln["C"] * (m["m01"] - n * np.array(ys))   # < 2^45
            for k, v in rows.items():
                sel = f > 0 if k[1] == "P" else f < 0
                val = {"N": np.ones(len(xs), np.int64), "X": np.array(xs), "Y": np.array(ys)}[k[0]]
                assert np.array_equal(v, np.bincount(np.array(ys)[sel], val[sel], mask.shape[0])), k
    assert on_line > 0              # pixels on a line (F = 0) were exercised


# --- choose_line, direction, c21 (SPEC 4.6, 4.7) -------------------------------------------------------------

def test_choose_line_is_the_first_unequal_split():
    n = 1024

    def sp(np_, nq):
        return {"NP": np_, "NQ": nq}

    thr = 2560                      # sides unequal when |NP - NQ| * 2^16 > thr * N, i.e. |NP - NQ| > 40
    assert post.choose_line([sp(492, 532), sp(491, 533)], n, thr) == 2      # 40 is equal, 42 not
    assert post.choose_line([sp(0, 1024), sp(1024, 0), sp(300, 700)], n, thr) == 3
    assert post.choose_line([sp(1, 1000)], n, thr) == 1
    assert post.choose_line([sp(512, 512), sp(492, 532)], n, thr) == 0
    assert post.choose_line([sp(512, 513)], n, 0) == 1 and post.choose_line([sp(512, 512)], n, 0) == 0
    assert post.choose_line([], n, 0) == 0


def test_direction_points_to_the_smaller_side():
    rng = np.random.default_rng(11)
    worst = 0.0
    for mask in masks(12, 20):
        xs, ys = pixels(mask, 300, 200)
        m = raw_moments(xs, ys)
        n = m["m00"]
        c, s = (int(v) for v in rng.integers(1, 1 << 19, 2))
        sp = split_by_pixel(xs, ys, {"C": c * int(rng.choice([-1, 1])), "S": s}, m)
        for side in ("P", "Q"):
            if sp["N" + side] == 0:
                continue
            sp2 = dict(sp)
            other = "Q" if side == "P" else "P"
            sp2["N" + other] = sp["N" + side] + 1 if sp["N" + other] <= sp["N" + side] else sp["N" + other]
            dr = post.direction(sp2, m, P)
            ns, xsum, ysum = sp["N" + side], sp["X" + side], sp["Y" + side]
            vx = Fraction(xsum, ns) - Fraction(m["m10"], n)
            vy = Fraction(m["m01"], n) - Fraction(ysum, ns)           # screen y points up
            assert dr["dx"] == n * ns * vx and dr["dy"] == n * ns * vy
            assert dr["area_small"] == ns and dr["area_large"] == sp2["N" + other]
            worst = max(worst, angle_err(deg(dr["angle"]), math.degrees(math.atan2(vy, vx))))
    assert worst < 5e-5             # measured 1.9e-5 degree
    # equal sides: P counts as the smaller one
    tie = {"NP": 2, "XP": 2 * 5, "YP": 2 * 3, "NQ": 2, "XQ": 2 * 1, "YQ": 2 * 3}
    m = {"m00": 4, "m10": 12, "m01": 12}
    dr = post.direction(tie, m, P)
    assert (dr["dx"], dr["dy"], dr["angle"]) == (4 * 10 - 2 * 12, 0, 0)


def test_c21_angle():
    rng = np.random.default_rng(13)
    worst = 0.0
    for re, im in rng.integers(-(1 << 62), 1 << 62, (300, 2)):
        re, im = int(re) << int(rng.integers(0, 40)), int(im) << int(rng.integers(0, 40))
        a = post.c21({"Re": re, "Im": im})
        worst = max(worst, angle_err(deg(a), math.degrees(math.atan2(-im, re))))
    assert worst < 5e-5             # measured 2.0e-5 degree
    assert post.c21({"Re": 0, "Im": 0}) == 0
    assert post.c21({"Re": 0, "Im": -5}) == TURN >> 2


# --- post_frame decisions (SPEC 4.6, 4.8) --------------------------------------------------------------------

def flags_of(fields):
    return {name for name, bit in FLAGS.items() if fields["flags"] >> bit & 1}


def record(img, **regs):
    core = Core()
    regs.setdefault("MIN_AREA", 0)
    for k, v in regs.items():
        core.write(k, v)
    core.write("FRAME_H", img.shape[0])
    (r,) = core.feed(*frame_beats(img))
    return r.fields


def tee(angle, size=80, side=160):
    """A gray frame with a tee: bar and stem, no centre of symmetry."""
    img = np.full((side, side), 20, np.uint8)
    c = np.array([side / 2 + 0.3, side / 2 - 0.2])
    u = np.array([math.cos(math.radians(angle)), -math.sin(math.radians(angle))])
    v = np.array([-u[1], u[0]])
    bar = [c + 0.5 * size * u * sx + 0.1 * size * v * sy for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    stem = [c + 0.1 * size * u * sx + size * v * sy for sx, sy in ((-1, 0.1), (1, 0.1), (1, 0.8), (-1, 0.8))]
    for poly in (bar, stem):
        cv2.fillPoly(img, [np.round(np.array(poly) * 16).astype(np.int32)], 220, cv2.LINE_8, 4)
    return img


def lirs_by_pixel(mask, eq=0.01, lines=2):
    """Binary LIRS in floats, pixel by pixel (paper 3.2): (direction degrees, n, smaller area) or None."""
    ys, xs = np.nonzero(mask)
    xb, yb = xs.mean(), ys.mean()
    dx, dy = xs - xb, ys - yb
    axis = 0.5 * math.degrees(math.atan2(-2 * np.mean(dx * dy), np.mean(dx * dx) - np.mean(dy * dy)))
    for n in range(1, lines + 1):
        phi = math.radians(axis + 90.0 * n)
        f = math.sin(phi) * -dx + math.cos(phi) * -dy
        sides = [f > 0, f < 0]
        counts = [int(s.sum()) for s in sides]
        if min(counts) >= 1 and abs(counts[0] - counts[1]) > eq * len(xs):
            s = sides[0] if counts[0] <= counts[1] else sides[1]
            return math.degrees(math.atan2(-dy[s].mean(), dx[s].mean())), n, int(s.sum())
    return None


def test_direction_and_flags_of_clean_parts():
    worst = 0.0
    for angle in (0.0, 30.0, 137.0, 251.0):
        img = tee(angle)
        mask = img >= 128
        f = record(img, REF_ANGLE=1 << 20)
        assert flags_of(f) == set()
        assert f["rotation"] == (f["direction"] - (1 << 20)) % TURN
        want, n, small = lirs_by_pixel(mask)
        assert (f["n_used"], f["area_small"], f["area_large"]) == (n, small, f["m00"] - small)
        worst = max(worst, angle_err(deg(f["direction"]), want))
        ys, xs = np.nonzero(mask)
        assert (f["xmin"], f["xmax"], f["ymin"], f["ymax"]) == (xs.min(), xs.max(), ys.min(), ys.max())
        assert (f["width"], f["height"], f["n_runs"]) == (160, 160, len(runs_of(mask)[0]))
    assert worst < 4e-5             # measured 1.2e-5 degree
    # too_small at N < MIN_AREA only
    n = f["m00"]
    assert "too_small" not in flags_of(record(img, MIN_AREA=n)) and "too_small" in flags_of(record(img, MIN_AREA=n + 1))


def test_centrosymmetric_part_reports_the_axis():
    img = np.full((60, 80), 20, np.uint8)
    img[20:40, 10:70] = 220                          # a 60 x 20 bar: centrosymmetric
    f = record(img, REF_ANGLE=(1 << 23) + 5)
    assert flags_of(f) == {"centrosymmetric"}
    assert f["overlap"] == f["m00"] == 1200
    assert f["direction"] == f["axis"] == 0
    assert f["rotation"] == (0 - (1 << 23) - 5) % (TURN >> 1)
    # CS_THR above 1: no part is centrosymmetric; the bar's sides are equal on both lines: no_split
    f = record(img, CS_THR=65537)
    assert flags_of(f) == {"no_split"} and f["n_used"] == 0 and f["direction"] == f["axis"]


def test_border_flag_on_each_edge():
    for sl in ((slice(0, 5), slice(10, 20)), (slice(10, 15), slice(0, 5)), (slice(25, 30), slice(10, 20)),
               (slice(10, 15), slice(35, 40))):
        img = np.zeros((30, 40), np.uint8)
        img[sl] = 255
        assert "border" in flags_of(record(img, MIN_AREA=0))
    img = np.zeros((30, 40), np.uint8)
    img[1:29, 1:39] = 255
    assert "border" not in flags_of(record(img, MIN_AREA=0))


def test_isotropic_flag_and_empty_frame():
    img = np.zeros((40, 40), np.uint8)
    img[10:30, 10:30] = 255
    assert flags_of(record(img, MIN_AREA=0)) == {"isotropic", "centrosymmetric"}
    f = record(np.zeros((8, 8), np.uint8), MIN_AREA=0)
    assert flags_of(f) == {"empty"} and f["xc"] == f["axis"] == f["direction"] == 0


# --- streaming stage (SPEC 3) --------------------------------------------------------------------------------

def test_binarize_polarity_and_threshold():
    g = np.arange(256, dtype=np.uint8).reshape(16, 16)
    regs = default_regs()
    for thr in (0, 1, 128, 255):
        regs.update(THRESHOLD=thr, CTRL=0)
        assert np.array_equal(binarize(g, regs), g >= thr)
        regs["CTRL"] = 1
        assert np.array_equal(binarize(g, regs), g < thr)


def test_line_runs_and_faulhaber():
    for mask in masks(14, 10) + [np.ones((3, 5), bool), np.zeros((2, 4), bool)]:
        assert all(np.array_equal(a, b) for a, b in zip(line_runs(mask), runs_of(mask)))
    for n in (-1, 0, 1, 2, 7, 4095):
        f = faulhaber(n)
        assert f == tuple(sum(x ** p for x in range(n + 1)) for p in range(4))
        assert all(type(v) is int for v in f)          # no floating point in the fixed path (SPEC)


def test_moments_and_row_sums_of_a_part():
    for mask in masks(15, 6):
        img = np.where(mask, 200, 10).astype(np.uint8)
        ctrl = FrameCtrl(P)
        ctrl.write("FRAME_H", img.shape[0])
        (fd,) = ctrl.feed(*frame_beats(img))
        (pd,) = part_label(fd, P)                    # the ellipse; its lone pixel is a speck
        part = mask.copy()
        n, lab = cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)
        part = lab == np.argmax(np.bincount(lab[mask]))
        xs, ys = pixels(part)
        assert pd.moments() == raw_moments(xs, ys) and pd.specks == n - 2
        rs = pd.row_sums()
        for p in range(4):
            assert [int(v) for v in rs[p]] == [sum(x ** p for x, y in zip(xs, ys) if y == row) for row in range(48)]


def test_register_writes_and_frame_ids():
    ctrl = FrameCtrl(P)
    assert ctrl.regs == {k: v[2] for k, v in REGS.items() if v[1] == "rw"}
    ctrl.write("THRESHOLD", 0x1FF)                  # 8 bits
    assert ctrl.regs["THRESHOLD"] == 0xFF
    with pytest.raises(ValueError):
        ctrl.write("ID", 1)
    one = np.full((1, 1), 255, np.uint8)
    ctrl.frame_id = 0xFFFE
    ids = []
    for _ in range(4):
        ids += [fd.frame_id for fd in ctrl.feed(*frame_beats(one))]
    assert ids == [0xFFFE, 0xFFFF, 0]                # FRAME_H = 0: each frame closes at the next SOF
    with pytest.raises(ValueError, match="^register ID is read-only$"):
        ctrl.write("ID", 1)
    # 0 after reset
    for c in (FrameCtrl(P), ctrl):
        c.reset()
        c.write("FRAME_H", 1)
        assert [fd.frame_id for fd in c.feed(*frame_beats(one))] == [0]


def test_dropped_beats_and_no_sof():
    ctrl = FrameCtrl(P)
    idle = np.full(7, 200, np.uint8), np.zeros(7, bool), np.zeros(7, bool)
    ctrl.feed(*idle)
    assert ctrl.dropped == 7 and ctrl.frame is None
    ctrl.feed(*idle)
    assert ctrl.dropped == 14
    ctrl.dropped = 7
    ctrl.write("FRAME_H", 2)
    (fd,) = ctrl.feed(*frame_beats(np.full((2, 3), 200, np.uint8)))
    assert fd.flags == {"no_sof"} and (fd.width, fd.height) == (3, 2)
    (fd,) = ctrl.feed(*frame_beats(np.full((2, 3), 200, np.uint8)))
    assert fd.flags == set() and ctrl.dropped == 7


def test_line_counters_saturate_at_16_bits():
    # lines longer than 65535 beats count as 65535 long: two such lines are equal
    p = Params(MAX_W=16)
    ctrl = FrameCtrl(p)
    ctrl.write("FRAME_H", 2)
    n = 70000
    data = np.full(2 * n + 3, 255, np.uint8)
    user = np.zeros(len(data), bool)
    user[0] = True
    last = np.zeros(len(data), bool)
    last[[n - 1, 2 * n + 2]] = True             # lines of 70000 and 70003 beats
    (fd,) = ctrl.feed(data, user, last)
    assert "bad_line" not in fd.flags and "oversize" in fd.flags
    assert (fd.width, fd.height) == (16, 2)
    assert area(fd) == 32


def test_short_and_cut_lines():
    ctrl = FrameCtrl(P)
    ctrl.write("FRAME_H", 3)
    d, u, l = frame_beats(np.full((3, 5), 255, np.uint8))
    l = l.copy()
    l[7] = True                                  # the second line ends after 3 beats
    fds = ctrl.feed(d, u, l)
    assert "bad_line" in fds[0].flags and fds[0].width == 5
    # a frame cut by a SOF: the cut line counts, the width is the first line's
    ctrl = FrameCtrl(P)
    ctrl.write("FRAME_H", 4)
    d, u, l = frame_beats(np.full((4, 6), 255, np.uint8))
    (fd,) = ctrl.feed(d[:15], u[:15], l[:15]) + ctrl.feed(d, u, l)[:1]
    assert {"bad_line", "truncated"} <= fd.flags and (fd.width, fd.height) == (6, 3)
    assert area(fd) == 15
    # a frame whose first line is cut: width = the cut length
    ctrl = FrameCtrl(P)
    (fd,) = ctrl.feed(d[:4], u[:4], l[:4]) + ctrl.feed(d, u, l)[:1]
    assert (fd.width, fd.height, area(fd)) == (4, 1, 4)


def test_oversize_height_keeps_max_h_lines():
    p = Params(MAX_H=16)
    img = np.full((20, 3), 255, np.uint8)
    core = Core(p)
    core.write("FRAME_H", 20)
    (r,) = core.feed(*frame_beats(img))
    assert r.fields["height"] == 16 and r.fields["m00"] == 48 and "oversize" in flags_of(r.fields)


def test_core_counts_records_and_frame_beats():
    img = tee(10.0)
    d, u, l = frame_beats(img > 0)                  # any image becomes 8-bit beats
    assert (d.dtype, u.dtype, l.dtype) == (np.uint8, bool, bool)
    assert np.array_equal(d, (img > 0).astype(np.uint8).ravel()) and u.sum() == 1 and l.sum() == img.shape[0]
    d, u, l = frame_beats(img)
    core = Core()
    assert core.frames == 0 and core.regs == default_regs()
    core.write("FRAME_H", img.shape[0])
    (r,) = core.feed(d, u, l)
    assert "split_rows" not in r.inter              # per-row sums only on request
    core.feed(d, u, l)
    assert core.frames == 2
    core.reset()
    assert core.frames == 0 and core.dropped == 0 and core.regs["FRAME_H"] == 0
    core = Core(per_row=True)
    core.write("FRAME_H", img.shape[0])
    (r,) = core.feed(d, u, l)
    assert len(r.inter["split_rows"]) == len(r.inter["splits"]) >= 1


def test_third_moments_of_a_skewed_full_frame_fit_m3_w():
    # the triangle x <= y over 2048 lines: Re, Im take 88 bits, more than A..T (M2_W = 70), and fit M3_W
    f = [faulhaber(y) for y in range(2048)]
    m = {f"m{p}{q}": sum(y ** q * f[y][p] for y in range(2048)) for p in range(4) for q in range(4 - p)}
    cm = post.central_moments(m, P)
    assert abs(cm["Re"]).bit_length() >= P.M2_W and abs(cm["Im"]).bit_length() >= P.M2_W
    assert max(abs(cm[k]) for k in "ABCT").bit_length() < P.M2_W


def test_post_frame_record_and_intermediate_values():
    img = tee(40.0)
    ctrl = FrameCtrl(P)
    ctrl.write("FRAME_H", img.shape[0])
    fds = ctrl.feed(*frame_beats(img)) + ctrl.feed(*frame_beats(img))
    r = post.post_frame(part_label(fds[1], P)[0], P)
    assert "split_rows" not in r.inter and r.fields["frame_id"] == 1
    xs, ys = pixels(img >= 128)
    assert r.inter["central"] == post.central_moments(raw_moments(xs, ys), P)
    assert r.inter["overlap"] == r.fields["overlap"] and r.inter["direction"]["angle"] == r.fields["direction"]
    # c21 = (mu30 + mu12) + i (mu21 + mu03), screen y up: the angle of (Re, -Im)
    n = len(xs)
    u, v = [n * x - sum(xs) for x in xs], [n * y - sum(ys) for y in ys]
    re = sum(a ** 3 + a * b * b for a, b in zip(u, v))
    im = sum(a * a * b + b ** 3 for a, b in zip(u, v))
    assert angle_err(deg(r.fields["c21"]), math.degrees(math.atan2(-im, re))) < 2e-5     # measured 6.5e-6 degree


def test_line_count_follows_iter_limit():
    img = tee(40.0)
    for limit, lines in ((0, 1), (1, 1), (2, 2), (9, 2)):
        core = Core()
        core.write("ITER_LIMIT", limit)
        core.write("FRAME_H", img.shape[0])
        (r,) = core.feed(*frame_beats(img))
        assert len(r.inter["lines"]) == len(r.inter["splits"]) == lines


def test_centrosymmetric_at_exactly_cs_thr():
    img = np.zeros((48, 80), np.uint8)
    img[8:40, 8:72] = 255                            # 64 x 32 = 2048 pixels, overlap 2048
    f = record(img, CS_THR=65536)                    # overlap * 2^16 == CS_THR * N
    assert f["overlap"] == f["m00"] == 2048 and "centrosymmetric" in flags_of(f)


def test_table_full_only_beyond_max_runs():
    p = Params(MAX_RUNS=8)
    for lines, full in ((8, False), (9, True)):
        img = np.zeros((lines + 2, 12), np.uint8)
        img[1:lines + 1, 3:9] = 255                  # one run per line
        core = Core(p)
        core.write("FRAME_H", img.shape[0])
        core.write("MIN_AREA", 0)
        (r,) = core.feed(*frame_beats(img))
        assert ("table_full" in flags_of(r.fields)) == full and r.fields["n_runs"] == 8


def test_result_pack_refuses_fields_that_do_not_fit():
    fields = dict.fromkeys(post.FIELDS, 0)
    assert post.unpack(post.result_pack(dict(fields, axis=(1 << 24) - 1)))["axis"] == (1 << 24) - 1
    for bad in (1 << 24, -1):
        with pytest.raises(AssertionError, match=f"^record field axis = {bad} does not fit 24 bits$"):
            post.result_pack(dict(fields, axis=bad))


def test_moments_of_large_random_parts_are_exact():
    # 4096 wide: sums beyond 2^53, which a float accumulation would round
    p = Params(MAX_W=4096, MAX_H=4096, MAX_RUNS=65535, MAX_PARTS=255)
    mask = np.repeat(np.random.default_rng(22).random((600, 128)) < 0.7, 32, axis=1)
    ctrl = FrameCtrl(p)
    ctrl.write("FRAME_H", 600)
    (fd,) = ctrl.feed(*frame_beats(mask.astype(np.uint8) * 200))
    pds = part_label(fd, p)
    _, lab = cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)
    parts = [m for m in (lab == k for k in range(1, lab.max() + 1)) if m.sum() >= 16]
    assert len(pds) == len(parts) and sum(len(pd.runs[0]) for pd in pds) < 65535
    want = []
    for part in parts:
        ys, xs = (v.astype(np.int64) for v in np.nonzero(part))    # every per-pixel sum < 2^63
        want.append({f"m{p}{q}": int((xs ** p * ys ** q).sum()) for p in range(4) for q in range(4 - p)})
    got = [pd.moments() for pd in pds]
    assert sorted(got, key=lambda m: m["m00"]) == sorted(want, key=lambda m: m["m00"])
    assert max(m["m30"] for m in got) > 1 << 54
    assert all(pd.row_sums().dtype == np.int64 and pd.row_sums().shape == (4, 600) for pd in pds)


def stream(lengths, sof=(0,), frame_h=0, value=255):
    """Beats of lines with the given lengths; SOF on the beats listed."""
    n = sum(lengths)
    data = np.full(n, value, np.uint8)
    user = np.zeros(n, bool)
    user[list(sof)] = True
    last = np.zeros(n, bool)
    last[np.cumsum(lengths) - 1] = True
    return data, user, last


def test_line_lengths_against_the_first_line():
    p = Params(MAX_W=16)
    cases = (([5, 3, 5], True, 13), ([4, 6, 4], True, 12), ([16, 16], False, 32), ([6, 6, 6], False, 18))
    for lengths, bad, m00 in cases:
        ctrl = FrameCtrl(p)
        ctrl.write("FRAME_H", len(lengths))
        (fd,) = ctrl.feed(*stream(lengths))
        # later lines are cut to the first line's length; a line of exactly MAX_W is no oversize
        assert ("bad_line" in fd.flags) == bad and area(fd) == m00, lengths
        assert "oversize" not in fd.flags and fd.width == lengths[0]


def test_lines_beyond_max_h_in_separate_chunks():
    p = Params(MAX_H=16)
    ctrl = FrameCtrl(p)
    ctrl.write("FRAME_H", 20)
    d, u, l = frame_beats(np.full((20, 3), 255, np.uint8))
    fds = []
    for row in range(20):                            # one line per chunk
        fds += ctrl.feed(d[3 * row:3 * row + 3], u[3 * row:3 * row + 3], l[3 * row:3 * row + 3])
    (fd,) = fds
    assert (fd.height, area(fd)) == (16, 48) and "oversize" in fd.flags


def test_several_frames_and_idle_beats_in_one_chunk():
    # idle beats, a frame cut mid-line by the next SOF, two whole frames closed by SOFs, all in one chunk
    idle = stream([4], sof=())
    cut = stream([6, 6, 3], value=200)
    cut[2][-1] = False                               # its third line has no end: cut by the next SOF
    a = stream([6, 6, 6, 6])
    b = stream([6, 6])
    last = stream([1])
    chunk = [np.concatenate(v) for v in zip(idle, cut, a, b, last)]
    ctrl = FrameCtrl(P)
    fds = ctrl.feed(*chunk)
    assert ctrl.dropped == 4
    assert [(fd.width, fd.height, area(fd)) for fd in fds] == [(6, 3, 15), (6, 4, 24), (6, 2, 12)]
    assert [sorted(fd.flags) for fd in fds] == [["bad_line", "no_sof"], [], []]
    # idle beats after a closed frame, in the same chunk
    ctrl = FrameCtrl(P)
    ctrl.write("FRAME_H", 2)
    fds = ctrl.feed(*[np.concatenate(v) for v in zip(b, idle)])
    assert len(fds) == 1 and ctrl.dropped == 4


def test_a_cut_first_line_is_a_bad_line():
    ctrl = FrameCtrl(P)
    d, u, l = stream([5])
    (fd,) = ctrl.feed(d[:3], u[:3], l[:3]) + ctrl.feed(d, u, l)
    assert fd.flags == {"bad_line"} and (fd.width, fd.height) == (3, 1)
