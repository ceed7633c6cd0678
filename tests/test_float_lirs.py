# SPDX-License-Identifier: Apache-2.0
"""Float LIRS against rendered ground truth: segmentation, sweeps, the shape library, several parts, REMC."""

import math

import cv2
import numpy as np
import pytest

from lirs import measure as M
from lirs.angles import angle_diff
from lirs.camera import plane_to_image
from lirs.config import LirsConfig
from lirs.preprocess import PreprocessConfig, find_parts
from lirs.scene import Placement, Scene, random_scene, render
from lirs.shapes import SHAPE_NAMES, SHAPE_SYMMETRY
from lirs.sort import sort_scene
from lirs.sweep import SweepSpec, run as run_sweep, summary

CFG = LirsConfig()


# --- segmentation -------------------------------------------------------------------------------------------

def _blobs(seed, h=240, w=320):
    rng = np.random.default_rng(seed)
    img = np.full((h, w), 20, np.uint8)
    for _ in range(12):
        cv2.ellipse(img, (int(rng.integers(0, w)), int(rng.integers(0, h))),
                    (int(rng.integers(2, 40)), int(rng.integers(2, 30))), float(rng.uniform(0, 180)), 0, 360,
                    230, -1)
    cv2.rectangle(img, (100, 60), (220, 180), 230, -1)
    cv2.rectangle(img, (115, 75), (205, 165), 20, -1)          # a hole ...
    cv2.circle(img, (160, 120), 20, 230, -1)                     # ... with a part inside it
    img[rng.random((h, w)) < 0.01] = 230                         # specks
    return img


@pytest.mark.parametrize("seed", range(4))
def test_find_parts_matches_full_frame_labelling(seed):
    img = _blobs(seed)
    pre = PreprocessConfig(min_blob=16)
    n, labels, stats, _ = cv2.connectedComponentsWithStats((img >= CFG.threshold).astype(np.uint8), connectivity=8)
    expect = sorted((int(s[1]), int(s[0]), int(s[0] + s[2] - 1), int(s[1] + s[3] - 1), int(s[4]))
                    for s in stats[1:] if s[4] >= pre.min_blob)
    parts = find_parts(img, CFG, pre, pad=3)
    got = sorted((p.bbox[1], p.bbox[0], p.bbox[2], p.bbox[3], int(p.mask.sum())) for p in parts)
    assert got == expect
    for p in parts:
        ox, oy = p.origin
        ys, xs = np.nonzero(p.mask)
        full = labels[oy:oy + p.mask.shape[0], ox:ox + p.mask.shape[1]]
        assert np.array_equal(p.mask, full == labels[oy + ys[0], ox + xs[0]])
        assert np.array_equal(p.gray, img[oy:oy + p.mask.shape[0], ox:ox + p.mask.shape[1]])
    assert [p.label for p in parts] == list(range(1, len(parts) + 1))


def test_dark_polarity_and_otsu_find_the_same_parts():
    img = _blobs(7)
    bright = find_parts(img, CFG)
    dark = find_parts(255 - img, LirsConfig(polarity="dark", threshold=255 - CFG.threshold))
    otsu = find_parts(img, CFG, PreprocessConfig(threshold="otsu"))
    assert [p.bbox for p in dark] == [p.bbox for p in bright] == [p.bbox for p in otsu]


def test_blank_frames_have_no_parts():
    assert M.measure_image(np.full((50, 60), 30, np.uint8), CFG) == []
    assert M.measure_image(np.zeros((50, 60), np.uint8), CFG) == []


def test_square_fraction_against_supersampling():
    g = (np.arange(200) + 0.5) / 200 - 0.5
    x, y = np.meshgrid(g, g)
    rng = np.random.default_rng(1)
    for phi in list(rng.uniform(0, 2 * math.pi, 40)) + [0.0, 1e-4, math.pi / 2, math.pi / 4]:
        nx, ny = math.cos(phi), math.sin(phi)
        for s in (-0.8, -0.6, -0.3, -0.05, 0.0, 0.2, 0.55, 0.8):
            f = M.square_fraction(np.array([s]), abs(nx), abs(ny))[0]
            assert f == pytest.approx(np.mean(nx * x + ny * y > -s), abs=2e-3)


# --- the paper's sweep ----------------------------------------------------------------------------------------

# the paper's 0.1 degree for binary (worst measured 0.034); sub-pixel: worst measured 0.00014
@pytest.mark.parametrize("mode,limit", [("binary", 0.1), ("subpixel", 0.0004)])
def test_plate_sweep_every_degree(mode, limit):
    spec = SweepSpec(shape="plate", size=420, width=640, height=640, start=1, stop=360, step=1)
    rows, _ = run_sweep(spec, lambda g: M.measure_image(g, CFG, mode))
    s = summary(rows, spec)
    assert s["measured"] == s["frames"] == 360 and s["flagged"] == 0
    assert s["max_abs_error_deg"] <= limit


def test_subpixel_beats_binary_over_several_shapes():
    worst = {}
    for shape in ("plate", "l_bracket", "key", "arrow", "notched_disc"):
        spec = SweepSpec(shape=shape, size=300, width=520, height=520, start=1, stop=360, step=23)
        worst[shape] = [summary(run_sweep(spec, lambda g: M.measure_image(g, CFG, mode))[0], spec)["max_abs_error_deg"]
                        for mode in M.MODES]
    assert all(sub < 0.0015 for _, sub in worst.values())      # worst measured 0.00051 (notched_disc)
    assert max(sub for _, sub in worst.values()) < 0.5 * max(b for b, _ in worst.values())


def test_subpixel_tolerates_noise_and_blur():
    spec = SweepSpec(shape="plate", size=420, width=640, height=640, start=1, stop=360, step=29, noise=3, blur=1.0)
    s = summary(run_sweep(spec, lambda g: M.measure_image(g, CFG, "subpixel"))[0], spec)
    assert s["max_abs_error_deg"] < 0.012                       # worst measured 0.0040


# --- the shape library -----------------------------------------------------------------------------------------

ANGLES = (1.0, 48.0, 97.0, 143.0, 188.0, 236.0, 281.0, 329.0)


def _frame(shape, angle, size=300, canvas=500):
    c = (canvas - 1) / 2
    return render(Scene(canvas, canvas, [Placement(shape, c + 0.27, c - 0.19, angle, size)]))[0]


# (binary, sub-pixel) bounds in degrees, 2 to 3 times the worst measured over ANGLES (in the comment)
LIBRARY_TOL = {
    "plate": (0.06, 0.0003),            # 0.026, 0.00009
    "l_bracket": (0.15, 0.0004),        # 0.071, 0.00014
    "tee": (0.04, 0.0004),              # 0.018, 0.00014
    "key": (0.1, 0.0015),               # 0.050, 0.00057
    "notched_disc": (0.7, 0.0015),      # 0.335, 0.00056
    "crescent": (0.17, 0.003),          # 0.081, 0.00135
    "arrow": (0.25, 0.001),             # 0.114, 0.00037
    "rectangle": (0.025, 0.0003),       # 0.012, 0.00011
    "ellipse": (0.08, 0.0006),          # 0.039, 0.00023
    "s_shape": (0.03, 0.0004),          # 0.015, 0.00014
    "parallelogram": (0.08, 0.0006),    # 0.038, 0.00026
}


@pytest.mark.parametrize("mode", M.MODES)
@pytest.mark.parametrize("shape", SHAPE_NAMES)
def test_library_shape_is_right_or_flagged(shape, mode):
    sym = SHAPE_SYMMETRY[shape]
    tol = LIBRARY_TOL.get(shape, (None, None))[M.MODES.index(mode)]
    ref = M.measure_image(_frame(shape, 0.0), CFG, mode)[0]
    for angle in ANGLES:
        (obj,) = M.measure_image(_frame(shape, angle), CFG, mode)
        if sym in ("none", "mirror"):
            assert obj["status"] == []
            assert abs(angle_diff(obj["direction_deg"] - ref["direction_deg"], angle)) < tol
        elif sym == "centro":
            assert "centrosymmetric" in obj["status"]
            if shape == "disc":
                assert obj["status"] == ["isotropic", "centrosymmetric"] and obj["rotation_deg"] is None
            else:
                assert abs(angle_diff(obj["direction_deg"] - ref["direction_deg"], angle, 180.0)) < tol
        else:
            assert obj["status"] == ["isotropic"]
            assert obj["direction_deg"] is None and obj["rotation_deg"] is None


@pytest.mark.parametrize("mode", M.MODES)
def test_dark_parts_measure_like_bright_ones(mode):
    img = _frame("key", 50.0)
    (bright,) = M.measure_image(img, CFG, mode)
    (dark,) = M.measure_image(255 - img, LirsConfig(polarity="dark", threshold=255 - CFG.threshold), mode)
    assert dark["area"] == pytest.approx(bright["area"], rel=1e-12)
    assert dark["direction_deg"] == pytest.approx(bright["direction_deg"], abs=1e-9)


def test_reference_image_sets_rotation_zero():
    ref = _frame("key", 20.0)
    (obj,) = M.measure_image(_frame("key", 137.0), CFG, "subpixel", reference=ref)
    assert angle_diff(obj["rotation_deg"], 117.0) == pytest.approx(0, abs=0.0015)    # key: see LIBRARY_TOL
    cfg = LirsConfig(ref_angle_deg=obj["direction_deg"])
    assert M.measure_image(_frame("key", 137.0), cfg, "subpixel")[0]["rotation_deg"] == pytest.approx(0, abs=1e-9)


def test_object_schema_and_moments():
    img = _frame("plate", 33.0)
    (obj,) = M.measure_image(img, CFG)
    assert set(obj) == {"bbox", "area", "moments", "centroid", "axis_deg", "direction_deg", "rotation_deg",
                        "c21_deg", "status", "lirs"}
    assert set(obj["lirs"]) == {"n", "line_deg", "areas", "vector", "overlap", "anisotropy"}
    ref = cv2.moments((img >= CFG.threshold).astype(np.uint8), binaryImage=True)
    assert obj["moments"] == {k: ref[k] for k in obj["moments"]}
    assert obj["area"] == sum(obj["lirs"]["areas"])
    assert 0 <= obj["direction_deg"] < 360 and 0 <= obj["axis_deg"] < 180 and 0 <= obj["c21_deg"] < 360


def test_small_and_border_parts_are_flagged():
    img = render(Scene(200, 200, [Placement("plate", 100, 100, 10, 10), Placement("key", 30, 150, 0, 150)]))[0]
    objs = M.measure_image(img, CFG)
    assert [o["status"] for o in objs] == [["too_small"], ["border"]]
    assert objs[0]["rotation_deg"] is None


def test_no_split_when_no_line_divides_unequally():
    # Forcing the equality threshold above every split of the plate leaves no usable line.
    (obj,) = M.measure_image(_frame("plate", 10.0), LirsConfig(eq_thr=0.5))
    assert obj["status"] == ["no_split"] and obj["direction_deg"] is None and obj["lirs"]["n"] == 2


# --- several parts per frame ---------------------------------------------------------------------------------

def alone_at(scene, part, angle):
    return Scene(scene.width, scene.height, [Placement(part["shape"], part["x"], part["y"], angle, part["size"])])


# (direction degrees, centroid px): worst measured binary 0.055, 0.075; sub-pixel 0.00053, 0.00024
@pytest.mark.parametrize("mode,tol,tol_px", [("binary", 0.15, 0.2), ("subpixel", 0.0015, 0.0008)])
def test_every_part_of_a_crowded_frame(mode, tol, tol_px):
    shapes = ("plate", "l_bracket", "key", "arrow", "tee", "rectangle", "ellipse")
    scene = random_scene(6, 1000, 800, shapes=shapes, size_range=(180, 300), seed=11)
    img, truth = render(scene)
    objs = M.measure_image(img, CFG, mode)
    assert len(objs) == len(scene.parts)
    for obj in objs:
        part = min(truth["parts"], key=lambda p: math.dist(p["centroid_px"], obj["centroid"]))
        assert math.dist(part["centroid_px"], obj["centroid"]) < tol_px
        alone = alone_at(scene, part, 0.0)
        (template,) = M.measure_image(render(alone)[0], CFG, mode)
        period = 180.0 if part["symmetry"] == "centro" else 360.0
        assert ("centrosymmetric" in obj["status"]) == (period == 180.0)
        assert abs(angle_diff(obj["direction_deg"] - template["direction_deg"], part["angle_deg"], period)) < tol


def test_sort_cell_brings_every_part_to_the_target():
    scene = random_scene(5, 1000, 800, shapes=("plate", "l_bracket", "key", "tee", "triangle"),
                         size_range=(200, 300), seed=4)
    rows, _, _ = sort_scene(scene, 30.0, lambda g: M.measure_image(g, CFG, "subpixel"))
    assert len(rows) == 5
    for r in rows:
        if r["shape"] == "triangle":
            assert not r["placed"] and r["rotation"] is None and "isotropic" in r["status"]
        else:
            assert abs(r["residual"]) < 0.002 and abs(r["true_residual"]) < 0.002     # worst measured 0.00079


# --- REMC -----------------------------------------------------------------------------------------------------

def test_remc_removes_the_tilt_error():
    spec = SweepSpec(shape="plate", size=420, start=1, stop=360, step=40, tilt=(10.0, 5.0))
    cam = spec.scene(0.0).camera
    mm = cam.pixel_mm * -cam.tz / cam.f_mm
    # The exact correction: image -> plane (mm) -> ideal pixels.
    a = np.array([[1 / mm, 0, (cam.width - 1) / 2], [0, 1 / mm, (cam.height - 1) / 2], [0, 0, 1]]) \
        @ np.linalg.inv(plane_to_image(cam))
    a /= a[2, 2]
    err = {}
    for remc in (None, a):
        for mode in M.MODES:
            rows, _ = run_sweep(spec, lambda g: M.measure_image(g, CFG, mode, remc))
            err[remc is None, mode] = summary(rows, spec)["max_abs_error_deg"]
    assert err[True, "binary"] > 0.5 and err[True, "subpixel"] > 0.5
    # worst measured: 1.5 uncorrected; corrected 0.015 binary, 0.000074 sub-pixel
    assert err[False, "binary"] < 0.04 and err[False, "subpixel"] < 0.0002


def test_remc_identity_changes_nothing():
    img = _frame("key", 71.0)
    for mode in M.MODES:
        plain, = M.measure_image(img, CFG, mode)
        same, = M.measure_image(img, CFG, mode, np.eye(3))
        assert same["direction_deg"] == pytest.approx(plain["direction_deg"], abs=1e-9)
        assert same["centroid"] == pytest.approx(plain["centroid"], abs=1e-9)
        assert angle_diff(same["rotation_deg"], plain["rotation_deg"]) == pytest.approx(0, abs=1e-9)
