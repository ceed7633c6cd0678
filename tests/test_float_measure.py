# SPDX-License-Identifier: Apache-2.0
"""The float measure (lirs.measure) against independent expectations: rendered ground truth, exact
pixel-square clipping, per-pixel LIRS in numpy and OpenCV moments."""

import math

import cv2
import numpy as np
import pytest

from lirs import measure as M
from lirs.config import LirsConfig
from lirs.errors import LirsError
from lirs.preprocess import Part, PreprocessConfig, find_parts
from lirs.scene import Placement, Scene, render

CFG = LirsConfig()
BG, FG = 30, 220                    # render's default gray levels


def wrap(a, period=360.0):
    return a % period


def angle_err(a, b, period=360.0):
    return abs((a - b + period / 2) % period - period / 2)


def frame(shape, angle, size=160, side=240, dx=0.27, dy=-0.19):
    c = (side - 1) / 2
    return render(Scene(side, side, [Placement(shape, c + dx, c + dy, angle, size)]))[0]


# --- exact geometry helpers (independent of measure.py) ------------------------------------------------------

def clip_area(poly, n, s):
    """Area of the polygon's part where n . p + s > 0 (Sutherland-Hodgman, then the shoelace formula)."""
    out = []
    for i in range(len(poly)):
        p, q = poly[i], poly[(i + 1) % len(poly)]
        fp, fq = n[0] * p[0] + n[1] * p[1] + s, n[0] * q[0] + n[1] * q[1] + s
        if fp > 0:
            out.append(p)
        if (fp > 0) != (fq > 0):
            t = fp / (fp - fq)
            out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return 0.5 * abs(sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(out, out[1:] + out[:1])))


SQUARE = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]


def lirs_by_pixel(w, cfg, fractional, jac=None):
    """Float LIRS by the paper (3.2) from pixel weights w (full image), pixel by pixel.

    Returns (centroid, axis, [(n, areas, smaller side's centroid or None)], direction or None).
    """
    ys, xs = np.nonzero(w)
    wt = w[ys, xs].astype(np.float64)
    x, y = xs.astype(np.float64), ys.astype(np.float64)
    a = wt.sum()
    cx, cy = (wt * x).sum() / a, (wt * y).sum() / a
    mu20, mu11, mu02 = ((wt * (x - cx) ** 2).sum(), (wt * (x - cx) * (y - cy)).sum(), (wt * (y - cy) ** 2).sum())
    axis = wrap(-0.5 * math.degrees(math.atan2(2 * mu11, mu20 - mu02)), 180.0)
    tried = []
    for n in range(1, cfg.iter_limit + 1):
        phi = math.radians(axis + n * cfg.alpha_deg)
        # normal of the line in image coordinates (y down): the line runs along (cos, -sin)
        nx, ny = math.sin(phi), math.cos(phi)
        d = nx * (x - cx) + ny * (y - cy)
        frac = (d > 0).astype(np.float64)
        if fractional:
            reach = 0.5 * (abs(nx) + abs(ny))          # pixel squares farther away lie on one side
            for i in np.flatnonzero(np.abs(d) < reach):
                frac[i] = clip_area(SQUARE, (nx, ny), d[i])
        a1 = (wt * frac).sum()
        a2 = a - a1
        small = None
        if abs(a1 - a2) > cfg.eq_thr * a:
            ws = wt * frac if a1 < a2 else wt * (1 - frac)
            small = ((ws * x).sum() / ws.sum(), (ws * y).sum() / ws.sum())
        tried.append((n, sorted([a1, a2]), small))
        if small:
            return (cx, cy), axis, tried, wrap(math.degrees(math.atan2(-(small[1] - cy), small[0] - cx)))
    return (cx, cy), axis, tried, None


# --- square_fraction and the sub-pixel line cut -------------------------------------------------------------

def test_square_fraction_is_the_exact_clipped_area():
    rng = np.random.default_rng(1)
    worst = 0.0
    for phi in list(rng.uniform(0, 2 * math.pi, 60)) + [0.0, math.pi / 4, math.pi / 2, 1e-9]:
        nx, ny = math.cos(phi), math.sin(phi)
        s = np.linspace(-0.8, 0.8, 33)
        got = M.square_fraction(s, abs(nx), abs(ny))
        want = [clip_area(SQUARE, (nx, ny), v) for v in s]
        worst = max(worst, float(np.max(np.abs(got - want))))
    assert worst < 1e-15            # measured 2.2e-16


@pytest.mark.parametrize("phi", [45.0, 30.0, 0.0, 101.0])
def test_side_weights_cut_every_pixel_square_exactly(phi):
    rng = np.random.default_rng(int(phi))
    w = rng.uniform(0.2, 1.0, (30, 40))
    pts = M.Points(w, (5, 7), None)
    cx, cy = 24.3, 21.9
    got = pts.side_weights(cx, cy, phi, True)
    nx, ny = math.sin(math.radians(phi)), math.cos(math.radians(phi))
    want = np.array([clip_area(SQUARE, (nx, ny), nx * (x - cx) + ny * (y - cy)) for x, y in zip(pts.x, pts.y)])
    assert np.max(np.abs(got - pts.w * want)) < 5e-16     # measured 1.1e-16
    # binary: whole pixels by the side of their centre; centres on the line go to the other side
    d = nx * (pts.x - cx) + ny * (pts.y - cy)
    assert np.array_equal(pts.side_weights(cx, cy, phi, False), pts.w * (d > 0))
    if phi == 0.0:                                      # a row of centres on the line: on neither side
        on = pts.y == 20.0
        assert on.any() and not pts.side_weights(cx, 20.0, phi, False)[on].any()


def test_side_weights_under_a_projective_correction():
    # REMC maps pixel squares to (nearly) parallelograms J * square: cut each exactly in the corrected plane
    a = np.array([[1.02, 0.03, -2.0], [-0.01, 0.98, 3.0], [2e-4, -1e-4, 1.0]])
    w = np.random.default_rng(3).uniform(0.2, 1.0, (20, 25))
    pts = M.Points(w, (100, 80), a)
    cx, cy = float(np.mean(pts.x)) + 0.13, float(np.mean(pts.y)) - 0.21
    for phi in (20.0, 45.0, 133.0):
        got = pts.side_weights(cx, cy, phi, True)
        nx, ny = math.sin(math.radians(phi)), math.cos(math.radians(phi))
        worst = 0.0
        for i in range(len(pts.x)):
            j = np.array([[pts.jac[0][0][i], pts.jac[0][1][i]], [pts.jac[1][0][i], pts.jac[1][1][i]]])
            poly = [tuple(j @ np.array(c)) for c in SQUARE]
            area = abs(np.linalg.det(j))
            frac = clip_area(poly, (nx, ny), nx * (pts.x[i] - cx) + ny * (pts.y[i] - cy)) / area
            worst = max(worst, abs(got[i] - pts.w[i] * frac))
        assert worst < 1e-15        # measured 2.2e-16


def test_points_follow_the_correction():
    a = np.array([[1.02, 0.03, -2.0], [-0.01, 0.98, 3.0], [2e-4, -1e-4, 1.0]])
    w = np.zeros((6, 7))
    w[1:5, 2:6] = np.arange(1, 17).reshape(4, 4) / 16
    pts = M.Points(w, (50, 40), a)
    ys, xs = np.nonzero(w)
    u, v = xs + 50.0, ys + 40.0

    def f(u, v):
        q = a @ np.array([u, v, np.ones_like(u)])
        return q[0] / q[2], q[1] / q[2]

    fx, fy = f(u, v)
    assert np.allclose(pts.x, fx, rtol=0, atol=3e-14) and np.allclose(pts.y, fy, rtol=0, atol=3e-14)  # 7e-15
    h = 1e-4                        # central differences: the Jacobian and its determinant
    du, dv = [(np.array(f(u + h, v)) - np.array(f(u - h, v))) / (2 * h),
              (np.array(f(u, v + h)) - np.array(f(u, v - h))) / (2 * h)]
    jac = np.array(pts.jac)
    assert np.allclose(jac[:, 0], du, rtol=0, atol=3e-10) and np.allclose(jac[:, 1], dv, rtol=0, atol=3e-10)  # 7.5e-11
    det = du[0] * dv[1] - du[1] * dv[0]
    assert np.allclose(pts.w, w[ys, xs] * np.abs(det), rtol=5e-10, atol=0)     # measured 1.4e-10
    plain = M.Points(w, (50, 40), None)
    assert np.array_equal(plain.x, u) and np.array_equal(plain.y, v) and plain.jac is None
    assert np.array_equal(M.Points(w > 0, (0, 0), None).w, np.ones(16))
    empty = M.Points(np.zeros((3, 3)), (0, 0), None)
    assert len(empty.x) == len(empty.y) == len(empty.w) == 0


# --- gray levels, weights, self-overlap ---------------------------------------------------------------------

def shifted(mask, r, combine):
    """AND (erosion) or OR (dilation) of the mask over a (2r+1)^2 square, outside the image counting as 0."""
    p = np.pad(mask, r)
    out = np.ones_like(mask) if combine is np.logical_and else np.zeros_like(mask)
    for dy in range(2 * r + 1):
        for dx in range(2 * r + 1):
            out = combine(out, p[dy:dy + mask.shape[0], dx:dx + mask.shape[1]])
    return out


def dilate3(mask):
    return shifted(mask, 1, np.logical_or)


def test_gray_levels_are_medians_away_from_the_edge():
    rng = np.random.default_rng(4)
    g = rng.integers(0, 100, (40, 50)).astype(np.uint8)
    mask = np.zeros((40, 50), bool)
    mask[8:30, 10:22] = True
    mask[14:18, 22:40] = True                           # a thin arm: no inner pixel of it
    g[mask] = rng.integers(128, 256, int(mask.sum()))
    g[2:5, 44:48] = 250                                 # another part, in the roi: no background
    g[shifted(mask, 2, np.logical_or) & ~shifted(mask, 1, np.logical_or)] = 127     # 2 px out: not outside
    binary = g >= 128
    part = Part(1, (0, 0, 0, 0), (0, 0), mask, g, binary, 128, False)
    inner = shifted(mask, 2, np.logical_and)            # 5 x 5 erosion and dilation
    outside = ~shifted(mask, 2, np.logical_or) & ~binary
    assert M.gray_levels(part, "bright") == (float(np.median(g[outside])), float(np.median(g[inner])))
    # no background visible: the extreme level of the polarity
    full = Part(1, (0, 0, 0, 0), (0, 0), np.ones((6, 6), bool), np.full((6, 6), 90, np.uint8),
                np.ones((6, 6), bool), 128, False)
    assert M.gray_levels(full, "bright") == (0.0, 90.0) and M.gray_levels(full, "dark") == (255.0, 90.0)
    # a part too thin to erode: all its pixels give the part level
    thin = np.zeros((9, 9), bool)
    thin[4, 2:7] = True
    gt = np.where(thin, 180, 20).astype(np.uint8)
    gt[4, 2] = 170
    assert M.gray_levels(Part(1, (0, 0, 0, 0), (0, 0), thin, gt, thin, 128, False), "bright") == (20.0, 180.0)


@pytest.mark.parametrize("levels", [(0.0, 255.0), (255.0, 0.0), (10.0, 10.5)])
def test_check_levels_accepts(levels):
    M.check_levels(levels)


@pytest.mark.parametrize("levels", [(10.0, 10.0), (-1.0, 100.0), (0.0, 256.0), (255.5, 5.0), (5.0, -0.1),
                                    (math.nan, 5.0), (5.0, math.nan)])
def test_check_levels_refuses(levels):
    with pytest.raises(LirsError, match="two different gray levels"):
        M.check_levels(levels)


def test_mass_is_the_clamped_ramp_on_the_edge_ring():
    g = np.full((20, 20), 30, np.uint8)
    g[5:15, 5:15] = 220
    g[5:15, 15] = 125                                   # half-covered edge pixels
    g[0, 0] = 200                                       # bright dirt far from the part: no weight
    g[4, 8] = 10                                        # darker than the background: weight 0
    mask = np.zeros((20, 20), bool)
    mask[5:15, 5:15] = True
    part = Part(1, (0, 0, 0, 0), (0, 0), mask, g, mask, 128, False)
    assert M.mass(part, CFG, "binary", None) is part.mask
    for levels in ((25.0, 215.0), (30.0, 220.0)):
        w = M.mass(part, CFG, "subpixel", levels)
        lo, hi = levels
        want = np.where(dilate3(mask), np.clip((g - lo) / (hi - lo), 0, 1), 0.0)
        assert np.allclose(w, want, rtol=0, atol=1e-12) and w[0, 0] == 0
    assert np.allclose(M.mass(part, CFG, "subpixel", None), want, atol=1e-12)      # estimated: (30, 220)
    # a dark part filling its roi: background 255, the part's median level 40 inside
    gd = np.full((8, 8), 40, np.uint8)
    gd[0] = 100
    dark = Part(1, (0, 0, 0, 0), (0, 0), np.ones((8, 8), bool), gd, np.ones((8, 8), bool), 128, False)
    w = M.mass(dark, LirsConfig(polarity="dark"), "subpixel", None)
    assert np.allclose(w, np.clip((gd - 255.0) / (40.0 - 255.0), 0, 1), rtol=0, atol=1e-12)
    with pytest.raises(LirsError, match="^sub-pixel mode needs different background and part gray levels$"):
        M.mass(Part(1, (0, 0, 0, 0), (0, 0), mask, np.full((20, 20), 90, np.uint8), mask, 128, False),
               CFG, "subpixel", None)


def test_self_overlap_counts_mirrored_weight():
    rng = np.random.default_rng(5)
    for _ in range(10):
        w = (rng.random((30, 36)) < 0.5) * rng.uniform(0.5, 1.0, (30, 36))
        w[:, :3] = w[:3, :] = 0
        cx2, cy2 = int(rng.integers(20, 40)), int(rng.integers(20, 34))      # centres on the half-pixel grid
        rot = np.zeros_like(w)
        for y, x in zip(*np.nonzero(w)):
            if 0 <= cy2 - y < 30 and 0 <= cx2 - x < 36:
                rot[cy2 - y, cx2 - x] = w[y, x]
        want = np.minimum(w, rot).sum() / w.sum()
        assert M.self_overlap(w, cx2 / 2, cy2 / 2) == pytest.approx(want, abs=1e-7)   # measured 2.4e-8
        # in float32, as the image warp: the mirror of a half-pixel grid centre is exact
        w32, r32 = w.astype(np.float32), rot.astype(np.float32)
        assert M.self_overlap(w, cx2 / 2, cy2 / 2) == float(np.minimum(w32, r32).sum() / w32.sum())


# --- measure_part / measure_image against per-pixel LIRS and ground truth ------------------------------------

@pytest.mark.parametrize("shape,angle", [("arrow", 17.0), ("key", 203.0), ("l_bracket", 291.0), ("tee", 66.0)])
def test_binary_mode_equals_per_pixel_lirs(shape, angle):
    img = frame(shape, angle)
    (obj,) = M.measure_image(img, CFG)
    mask = img >= CFG.threshold
    m = cv2.moments(mask.astype(np.uint8), binaryImage=True)
    assert obj["moments"] == {k: m[k] for k in obj["moments"]} and obj["area"] == m["m00"]
    assert all(type(v) is int for v in obj["moments"].values())    # binary moments are exact integers
    ys, xs = np.nonzero(mask)
    assert obj["bbox"] == [xs.min(), ys.min(), xs.max(), ys.max()]
    (cx, cy), axis, tried, direction = lirs_by_pixel(mask, CFG, False)
    assert obj["centroid"] == pytest.approx([cx, cy], abs=1e-12)
    assert angle_err(obj["axis_deg"], axis, 180.0) < 3e-13          # measured 8.5e-14 degree
    n, areas, small = tried[-1]
    assert obj["lirs"]["n"] == n and obj["lirs"]["areas"] == areas
    assert obj["lirs"]["line_deg"] == pytest.approx(wrap(axis + n * CFG.alpha_deg, 180.0), abs=1e-9)
    assert obj["lirs"]["vector"] == pytest.approx([small[0] - cx, small[1] - cy], abs=1e-12)
    assert angle_err(obj["direction_deg"], direction) < 1e-12      # measured 0 (both exact sums)
    assert obj["rotation_deg"] == pytest.approx(wrap(direction - CFG.ref_angle_deg), abs=1e-9)
    mu = {k: m[k] for k in ("mu20", "mu11", "mu02", "mu30", "mu21", "mu12", "mu03")}
    assert obj["lirs"]["anisotropy"] == pytest.approx(math.hypot(mu["mu20"] - mu["mu02"], 2 * mu["mu11"])
                                                      / (mu["mu20"] + mu["mu02"]), abs=1e-12)
    c21 = math.degrees(math.atan2(-(mu["mu21"] + mu["mu03"]), mu["mu30"] + mu["mu12"]))
    assert angle_err(obj["c21_deg"], c21) < 1e-9
    assert obj["status"] == [] and M.full_answer(obj)


@pytest.mark.parametrize("shape,angle", [("arrow", 17.0), ("key", 203.0), ("notched_disc", 129.0)])
def test_subpixel_mode_equals_per_pixel_lirs(shape, angle):
    img = frame(shape, angle)
    mask = img >= CFG.threshold
    for levels in ((25.0, 215.0), None):
        lo, hi = levels or (BG, FG)                      # None: estimated, render's levels
        w = np.where(dilate3(mask), np.clip((img - lo) / (hi - lo), 0, 1), 0.0)
        (cx, cy), axis, tried, direction = lirs_by_pixel(w, CFG, True)
        (obj,) = M.measure_image(img, CFG, "subpixel", levels=levels)
        assert obj["area"] == pytest.approx(w.sum(), rel=1e-12)
        assert obj["centroid"] == pytest.approx([cx, cy], abs=2e-13)     # measured 4.3e-14
        assert obj["lirs"]["n"] == tried[-1][0]
        assert obj["lirs"]["areas"] == pytest.approx(tried[-1][1], rel=1e-12)
        assert angle_err(obj["direction_deg"], direction) < 1e-12  # measured 2.0e-13 degree


def test_direction_is_the_rendered_angle():
    # The arrow's shaft side of the first line is the smaller one (unit arrow: 0.103 against 0.137 of area),
    # so its LIRS direction is its placement angle + 180 degrees.
    worst = {"binary": 0.0, "subpixel": 0.0}
    for angle in (0.0, 37.0, 90.0, 161.0, 222.0, 300.0):
        img = frame("arrow", angle, size=200, side=260)
        for mode in worst:
            (obj,) = M.measure_image(img, CFG, mode)
            worst[mode] = max(worst[mode], angle_err(obj["direction_deg"], angle + 180.0))
    assert worst["binary"] < 0.5    # measured 0.21 degree (binary discretisation)
    assert worst["subpixel"] < 0.003  # measured 0.00077 degree


def test_rotation_against_a_reference_angle_and_image():
    img = frame("key", 100.0)
    (obj,) = M.measure_image(img, LirsConfig(ref_angle_deg=350.0))
    assert angle_err(obj["rotation_deg"], obj["direction_deg"] - 350.0) < 1e-9 and 0 <= obj["rotation_deg"] < 360
    (rel,) = M.measure_image(frame("key", 160.0), CFG, "subpixel", reference=frame("key", 100.0))
    assert angle_err(rel["rotation_deg"], 60.0) < 5e-4   # measured 1.3e-4 degree
    assert rel["status"] == []                              # the same shape: no mismatch
    # the reference image is measured with the same settings as the frame
    b = math.radians(25.0)
    rot = np.array([[math.cos(b), math.sin(b), 0.0], [-math.sin(b), math.cos(b), 0.0], [0, 0, 1.0]])
    ref, cur = frame("key", 100.0), frame("key", 160.0)
    for kw in (dict(mode="subpixel", levels=(25.0, 215.0)), dict(mode="binary", remc=rot),
               dict(pre=PreprocessConfig(threshold=100))):
        (r,) = M.measure_image(ref, CFG, **kw)
        (o,) = M.measure_image(cur, CFG, **kw)
        (rel,) = M.measure_image(cur, CFG, **kw, reference=ref)
        assert angle_err(rel["rotation_deg"], o["direction_deg"] - r["direction_deg"]) < 1e-9
    # another shape as the reference: mismatch
    (bad,) = M.measure_image(cur, CFG, reference=frame("arrow", 0.0))
    assert bad["status"] == ["mismatch"]


def test_centrosymmetric_isotropic_and_small_parts():
    (bar,) = M.measure_image(frame("rectangle", 30.0), LirsConfig(ref_angle_deg=100.0))
    assert bar["status"] == ["centrosymmetric"] and bar["lirs"]["n"] == 0
    assert bar["direction_deg"] == bar["axis_deg"] and angle_err(bar["axis_deg"], 30.0, 180.0) < 0.05
    assert bar["rotation_deg"] == pytest.approx(wrap(bar["axis_deg"] - 100.0, 180.0), abs=1e-9)
    assert bar["lirs"]["overlap"] > CFG.cs_thr
    (disc,) = M.measure_image(frame("disc", 0.0), CFG)
    assert disc["status"] == ["isotropic", "centrosymmetric"] and disc["axis_deg"] is None
    assert disc["direction_deg"] is None and disc["rotation_deg"] is None
    (tri,) = M.measure_image(frame("triangle", 10.0), CFG)
    assert tri["status"] == ["isotropic"] and tri["direction_deg"] is None and tri["lirs"]["n"] == 0
    img = frame("key", 10.0)
    n = int((img >= CFG.threshold).sum())
    assert M.measure_image(img, LirsConfig(min_area=n))[0]["status"] == []
    small = M.measure_image(img, LirsConfig(min_area=n + 1))[0]
    assert small["status"] == ["too_small"] and small["centroid"] is None and small["direction_deg"] is None


def test_no_split_reports_the_last_line():
    cfg = LirsConfig(eq_thr=0.9, iter_limit=3, alpha_deg=50.0)
    (obj,) = M.measure_image(frame("key", 10.0), cfg)
    _, axis, tried, direction = lirs_by_pixel(frame("key", 10.0) >= 128, cfg, False)
    assert direction is None and obj["status"] == ["no_split"] and obj["direction_deg"] is None
    assert obj["lirs"]["n"] == 3 and obj["lirs"]["areas"] == tried[-1][1]
    assert obj["lirs"]["line_deg"] == pytest.approx(wrap(axis + 150.0, 180.0), abs=1e-9)


def test_levels_that_weigh_nothing_give_empty():
    (obj,) = M.measure_image(frame("key", 10.0), CFG, "subpixel", levels=(240.0, 250.0))
    assert obj["status"] == ["empty"] and obj["centroid"] is None and obj["area"] == 0
    # a weighted area below one pixel is still a part
    (obj,) = M.measure_image(frame("key", 10.0), CFG, "subpixel", levels=(219.9999, 255.0))
    assert 0 < obj["area"] < 1 and obj["status"] == [] and obj["direction_deg"] is not None


def test_measure_part_defaults_to_binary():
    img = frame("key", 10.0)
    (part,) = find_parts(img, CFG)
    assert M.measure_part(part, CFG) == M.measure_image(img, CFG)[0]


def test_preprocessing_settings_apply():
    img = frame("key", 10.0)
    (obj,) = M.measure_image(img, CFG, pre=PreprocessConfig(threshold=100))
    assert obj["area"] == int((img >= 100).sum()) != int((img >= CFG.threshold).sum())


def test_border_parts_keep_their_answer_but_are_flagged():
    img = frame("key", 0.0, dx=-40.0)
    (obj,) = M.measure_image(img[:, 35:], CFG)
    assert obj["status"][0] == "border" and not M.full_answer(obj)


def test_remc_rotation_turns_the_direction():
    b = math.radians(25.0)
    rot = np.array([[math.cos(b), math.sin(b), 0.0], [-math.sin(b), math.cos(b), 0.0], [0, 0, 1.0]])
    img = frame("key", 40.0)
    for mode in M.MODES:
        (plain,) = M.measure_image(img, CFG, mode)
        (turned,) = M.measure_image(img, CFG, mode, rot)
        assert angle_err(turned["direction_deg"], plain["direction_deg"] + 25.0) < 5e-13   # measured 1.1e-13
        assert turned["lirs"]["overlap"] == pytest.approx(plain["lirs"]["overlap"], abs=1e-12)
        assert turned["area"] == pytest.approx(plain["area"], rel=1e-12)
    scale = np.diag([2.0, 2.0, 1.0])
    (plain,) = M.measure_image(img, CFG)
    (big,) = M.measure_image(img, CFG, "binary", scale)
    assert big["area"] == pytest.approx(4 * plain["area"], rel=1e-12)
    assert big["centroid"] == pytest.approx([2 * c for c in plain["centroid"]], rel=1e-12)


def test_bad_mode_is_refused():
    with pytest.raises(LirsError, match="mode must be one of binary, subpixel, not 'exact'"):
        M.measure_image(frame("key", 0.0), CFG, "exact")
    with pytest.raises(LirsError):
        M.measure_image(frame("key", 0.0), CFG, "subpixel", levels=(5.0, 5.0))


# --- the trust rule: signature, reference, mismatch ----------------------------------------------------------

def obj_of(moments, status=(), direction=None, areas=None, rotation=None):
    return {"moments": moments, "area": moments["m00"], "status": list(status), "direction_deg": direction,
            "rotation_deg": rotation, "lirs": {"areas": areas}}


def test_signature_from_opencv_moments():
    img = frame("key", 75.0)
    (obj,) = M.measure_image(img, CFG)
    m = cv2.moments((img >= CFG.threshold).astype(np.uint8), binaryImage=True)
    a = m["m00"]
    s = M.signature(obj)
    assert s["area"] == a and s["direction"] == obj["direction_deg"]
    assert s["spread"] == pytest.approx((m["mu20"] + m["mu02"]) / a ** 2, rel=1e-9)
    assert s["anisotropy"] == pytest.approx(math.hypot(m["mu20"] - m["mu02"], 2 * m["mu11"]) / a ** 2, rel=1e-9)
    assert s["c21"] == pytest.approx(complex(m["mu30"] + m["mu12"], -(m["mu21"] + m["mu03"])) / a ** 2.5, rel=1e-9)
    assert s["c30"] == pytest.approx(complex(m["mu30"] - 3 * m["mu12"], m["mu03"] - 3 * m["mu21"]) / a ** 2.5,
                                     rel=1e-9)
    assert s["split"] == pytest.approx(obj["lirs"]["areas"][0] / a, rel=1e-12)
    centro = dict(obj, status=["centrosymmetric"])
    assert M.signature(centro)["direction"] is None and M.signature(centro)["split"] is None


def test_signature_distance_by_hand():
    r = {"area": 100.0, "spread": 2.0, "anisotropy": 1.0, "c21": 1 + 0j, "c30": 2j, "direction": 0.0,
         "split": 0.4}
    s = {"area": 110.0, "spread": 2.2, "anisotropy": 1.6, "c21": 1j, "c30": -1.5 + 0j, "direction": 90.0,
         "split": 0.35}
    d = M.signature_distance(s, r)
    assert d["area"] == pytest.approx(0.1)
    assert d["second"] == pytest.approx(0.6 / 2.0)                 # max(|0.2|, |0.6|) / spread
    # c21 turned by -direction: 1j * exp(-90 deg i) = 1 = the reference's: only |c30| differs
    assert d["third"] == pytest.approx(0.5 / 2.0 ** 1.5)
    assert d["split"] == pytest.approx(0.05)
    # without directions c21 is compared by magnitude, the split not at all
    s2 = dict(s, direction=None, c21=3 + 0j, split=None)
    d2 = M.signature_distance(s2, r)
    assert d2["third"] == pytest.approx(2.0 / 2.0 ** 1.5) and d2["split"] == 0.0
    d3 = M.signature_distance(dict(s, c21=-1j), r)                # the mirror image: c21 opposite
    assert d3["third"] == pytest.approx(2.0 / 2.0 ** 1.5)
    assert M.signature_distance(r, dict(r, direction=None))["third"] == 0.0


def test_reference_object_and_mismatch_flags():
    base = {"m00": 100.0, "m10": 500.0, "m01": 700.0, "m20": 3000.0, "m11": 3600.0, "m02": 5200.0,
            "m30": 2e4, "m21": 2.5e4, "m12": 3e4, "m03": 4e4}
    big = {k: v * (4.0 if k == "m00" else 1.0) for k, v in base.items()}
    good = obj_of(base, (), 10.0, [40.0, 60.0])
    centro = obj_of(big, ["centrosymmetric"], 20.0, None)
    cut = obj_of({k: 2 * v for k, v in big.items()}, ["border"], 30.0, [1.0, 2.0])
    nodir = obj_of({k: 3 * v for k, v in big.items()}, ["isotropic"], None)
    assert M.reference_object([good, centro, cut, nodir]) is centro
    assert M.reference_object([good, cut]) is good
    with pytest.raises(LirsError, match="^the reference image has no whole part with a measurable direction$"):
        M.reference_object([cut, nodir])
    twin = obj_of(dict(base), (), 10.0, [40.0, 60.0])
    turned = obj_of(dict(base), (), 80.0, [40.0, 60.0])         # the same moments: c21 did not turn along
    larger = obj_of({k: v * 1.2 for k, v in base.items()}, (), 10.0, [40.0, 60.0])
    empty = obj_of(dict.fromkeys(base, 0.0), ["empty"])
    tiny = obj_of({k: v / 200 for k, v in base.items()}, (), 10.0, [0.2, 0.3])     # area 0.5 pixel
    out = M.flag_mismatch([twin, turned, larger, empty, tiny], good)
    assert [o["status"] for o in out] == [[], ["mismatch"], ["mismatch"], ["empty"], ["mismatch"]]
    # each tolerance on its own: a part just inside every one is no mismatch
    sig = M.signature(good)
    for key, tol in M.MATCH_TOL.items():
        assert M.signature_distance(sig, sig)[key] == 0.0 < tol


def test_full_answer():
    assert M.full_answer({"rotation_deg": 0.0, "status": []})
    assert not M.full_answer({"rotation_deg": None, "status": []})
    assert not M.full_answer({"rotation_deg": 5.0, "status": ["border"]})


def test_thresholds_at_equality():
    # iso_thr, cs_thr and eq_thr hold their boundary: isotropic at <=, centrosymmetric at >=, equal sides at <=
    img = frame("key", 10.0)
    (obj,) = M.measure_image(img, CFG)
    assert obj["lirs"]["n"] == 1
    assert "isotropic" in M.measure_image(img, LirsConfig(iso_thr=obj["lirs"]["anisotropy"]))[0]["status"]
    assert "centrosymmetric" in M.measure_image(img, LirsConfig(cs_thr=obj["lirs"]["overlap"]))[0]["status"]
    a1, a2 = obj["lirs"]["areas"]
    eq = abs(a1 - a2) / obj["area"]
    assert eq * obj["area"] == abs(a1 - a2)          # the product is exact for this part
    assert M.measure_image(img, LirsConfig(eq_thr=eq))[0]["lirs"]["n"] != 1


def test_mismatch_tolerances_at_equality(monkeypatch):
    base = {"m00": 100.0, "m10": 500.0, "m01": 700.0, "m20": 3000.0, "m11": 3600.0, "m02": 5200.0,
            "m30": 2e4, "m21": 2.5e4, "m12": 3e4, "m03": 4e4}
    ref = obj_of(base, (), 10.0, [40.0, 60.0])
    other = {k: v * 1.2 for k, v in base.items()}
    d = M.signature_distance(M.signature(obj_of(other, (), 10.0, [41.0, 79.0])), M.signature(ref))
    for key in M.MATCH_TOL:
        monkeypatch.setattr(M, "MATCH_TOL", {k: d[k] if k == key else math.inf for k in d})
        (obj,) = M.flag_mismatch([obj_of(other, (), 10.0, [41.0, 79.0])], ref)
        assert obj["status"] == [], key             # a distance equal to its tolerance still matches
