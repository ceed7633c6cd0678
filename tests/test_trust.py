# SPDX-License-Identifier: Apache-2.0
"""Trustworthy answers: the reference-shape check, engines that agree or refuse, the core's ROI limit, the
all-part frame, the annotated overlay and the checks of every setting."""

import math

import numpy as np
import pytest

from lirs import engines, jsonio, overlay
from lirs import measure as M
from lirs.angles import angle_diff
from lirs.config import LirsConfig
from lirs.errors import LirsError
from lirs.fixed.params import Params
from lirs.preprocess import PreprocessConfig, find_parts
from lirs.raster import signed_area
from lirs.scene import Placement, Scene, render
from lirs.shapes import SHAPE_NAMES, SHAPE_SYMMETRY, get_shape
from lirs.sweep import SweepSpec

CFG = LirsConfig()
PRE = PreprocessConfig()
ANGLES = (7.0, 76.0, 145.0, 214.0, 283.0, 352.0)
# shapes whose answer can be full: the check must tell them from anything else
ASYMMETRIC = [s for s in SHAPE_NAMES if SHAPE_SYMMETRY[s] in ("none", "mirror")]


def measurer(engine):
    if engine in M.MODES:
        return lambda gray: M.measure_image(gray, CFG, engine)
    return lambda gray: engines.measure_image(gray, CFG, engine)


def largest(objects):
    return max(objects, key=lambda o: o["area"])


def frame(shape, angle, size=300.0, canvas=640):
    return render(Scene(canvas, canvas, [Placement(shape, canvas / 2 + 0.3, canvas / 2 - 0.2, angle, size)]))[0]


# --- the reference-shape check --------------------------------------------------------------------------------

NOISE_BLUR, TILT_8_8, TILT_12_6 = dict(noise=4.0, blur=0.8), dict(tilt=(8.0, 8.0)), dict(tilt=(12.0, -6.0))


@pytest.mark.parametrize("engine,look", [
    ("binary", NOISE_BLUR), ("binary", TILT_8_8), ("binary", TILT_12_6), ("subpixel", NOISE_BLUR),
    ("subpixel", TILT_12_6), ("fixed", NOISE_BLUR), ("fixed", TILT_8_8),
])
def test_every_library_part_matches_its_own_reference(engine, look):
    measure = measurer(engine)
    for size in (120.0, 420.0):
        for shape in SHAPE_NAMES:
            spec = SweepSpec(shape=shape, size=size, width=640, height=640, **look)
            ref = largest(measure(render(spec.scene(0.0))[0]))
            for seed, angle in enumerate(ANGLES, 1):
                spec = SweepSpec(shape=shape, size=size, width=640, height=640, seed=seed, **look)
                (obj,) = M.flag_mismatch(measure(render(spec.scene(angle))[0]), ref)
                assert "mismatch" not in obj["status"], (shape, size, angle)


def touching_plates():
    a = render(Scene(700, 400, [Placement("plate", 230, 200, 20, 300)]))[0]
    b = render(Scene(700, 400, [Placement("plate", 470, 200, 160, 300)]))[0]
    return np.maximum(a, b)


def without_a_tenth(img, side):
    """The part with a tenth of its area cut away from one side of the frame (side 0..3)."""
    turned = np.rot90(img, side).copy()
    share = np.cumsum((turned >= CFG.threshold).sum(axis=0)) / (turned >= CFG.threshold).sum()
    turned[:, :int(np.searchsorted(share, 0.1)) + 1] = 30
    return np.rot90(turned, -side).copy()


@pytest.mark.parametrize("engine", ["binary", "fixed"])
def test_touching_broken_and_wrong_parts_are_flagged(engine):
    measure = measurer(engine)
    ref = largest(measure(frame("plate", 0.0)))
    (touching,) = M.flag_mismatch(measure(touching_plates()), ref)
    assert M.MATCH_TOL["area"] < 1.0 and "mismatch" in touching["status"] and not M.full_answer(touching)
    for shape in ASYMMETRIC:
        whole = frame(shape, 0.0)
        ref = largest(measure(whole))
        for side in range(4):
            assert "mismatch" in largest(M.flag_mismatch(measure(without_a_tenth(whole, side)), ref))["status"]
    area = {s: abs(signed_area(get_shape(s, 300.0).rings)) for s in SHAPE_NAMES}
    for other in SHAPE_NAMES:
        ref = largest(measure(frame(other, 0.0)))
        for shape in ASYMMETRIC:
            if shape != other:
                obj = largest(measure(frame(shape, 37.0, 300.0 * math.sqrt(area[other] / area[shape]))))
                assert abs(obj["area"] / ref["area"] - 1) < 0.01
                assert "mismatch" in M.flag_mismatch([obj], ref)[0]["status"], (other, shape)


def test_mirror_image_of_a_chiral_part_is_flagged():
    img = frame("l_bracket", 0.0)
    ref = largest(M.measure_image(img, CFG))
    assert "mismatch" in M.flag_mismatch(M.measure_image(np.ascontiguousarray(img[:, ::-1]), CFG), ref)[0]["status"]
    assert "mismatch" not in M.flag_mismatch(M.measure_image(frame("l_bracket", 200.0), CFG), ref)[0]["status"]


def test_signature_from_record_fields_equals_the_float_one():
    img = render(Scene(700, 500, [Placement("key", 200, 250, 30, 250), Placement("l_bracket", 520, 240, 110, 260)]))[0]
    for fl, fx in zip(M.measure_image(img, CFG), engines.measure_image(img, CFG, "fixed")):
        a, b = M.signature(fl), M.signature(fx)
        assert a["area"] == b["area"] and a["split"] == b["split"]
        for k in ("spread", "anisotropy", "c21", "c30"):
            assert abs(a[k] - b[k]) <= 1e-9 * abs(a[k])
        assert abs(angle_diff(a["direction"], b["direction"])) < 0.01


# --- engines that agree or refuse ----------------------------------------------------------------------------

def test_core_with_enough_lines_agrees_and_the_default_core_refuses():
    cfg = LirsConfig(alpha_deg=5.0, iter_limit=8, eq_thr=0.2)
    img = render(Scene(400, 400, [Placement("l_bracket", 200.3, 199.8, 33.0, 300)]))[0]
    (fl,) = M.measure_image(img, cfg)
    (fx,) = engines.measure_parts(find_parts(img, cfg, PRE, pad=engines.ROI_PAD), cfg, "fixed", PRE,
                                  Params(N_LINES=8))
    assert fl["lirs"]["n"] == fx["lirs"]["n"] == 3 and fl["status"] == fx["status"] == []
    assert abs(angle_diff(fl["direction_deg"], fx["direction_deg"])) < 0.01
    with pytest.raises(LirsError, match="N_LINES = 2"):
        engines.measure_image(img, cfg, "fixed")


@pytest.mark.parametrize("field,value", [
    ("threshold", 256), ("threshold", True), ("threshold", 127.5), ("alpha_deg", 0.0), ("alpha_deg", 180.0),
    ("alpha_deg", "90"), ("alpha_deg", math.nan), ("iter_limit", 0), ("iter_limit", 256), ("iter_limit", 2.0),
    ("eq_thr", -0.01), ("cs_thr", 1.01), ("iso_thr", math.inf), ("min_area", -1), ("min_area", 2 ** 32),
    ("min_area", None), ("ref_angle_deg", math.inf), ("polarity", "grey"),
])
def test_every_setting_is_checked(field, value):
    with pytest.raises(LirsError, match=field):
        LirsConfig(**{field: value})


@pytest.mark.parametrize("field,value", [("open_px", 65), ("close_px", -1), ("min_blob", 0), ("threshold", 300),
                                         ("open_px", 1.5)])
def test_every_preprocessing_setting_is_checked(field, value):
    with pytest.raises(LirsError, match=field):
        PreprocessConfig(**{field: value})


def test_range_limits_are_accepted():
    cfg = LirsConfig(threshold=255, alpha_deg=179.9, iter_limit=255, eq_thr=0.0, cs_thr=1.0, min_area=0,
                     ref_angle_deg=-720.0)
    assert cfg.iter_limit == 255 and PreprocessConfig(open_px=64, close_px=64).open_px == 64


def test_json_output_refuses_nan():
    assert jsonio.dumps({"a": [1.5, None]}) == '{"a": [1.5, null]}'
    with pytest.raises(LirsError, match="not a finite number"):
        jsonio.dumps({"a": math.nan})


# --- frames --------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("engine", ["binary", "subpixel", "fixed"])
def test_all_part_frame_is_one_part_flagged_border(engine):
    for shape in ((60, 80), (70, 70)):
        (obj,) = measurer(engine)(np.full(shape, 255, np.uint8))
        assert obj["bbox"] == [0, 0, shape[1] - 1, shape[0] - 1] and obj["area"] == shape[0] * shape[1]
        assert "border" in obj["status"] and not M.full_answer(obj)
    assert measurer(engine)(np.full((60, 80), 20, np.uint8)) == []


@pytest.mark.parametrize("x0", [0, 1, 30])
@pytest.mark.parametrize("width", [2047, 2048])
def test_core_measures_parts_up_to_its_frame_size(width, x0):
    img = np.zeros((40, 2100), np.uint8)
    img[10:31, x0:x0 + width] = 200
    cfg = LirsConfig(min_area=0)
    (fl,) = M.measure_image(img, cfg)
    (fx,) = engines.measure_image(img, cfg, "fixed", roi=True)      # the image is wider than the core's frame
    assert fx["moments"] == fl["moments"] and fx["bbox"] == fl["bbox"] == [x0, 10, x0 + width - 1, 30]
    assert fx["status"] == fl["status"] == (["border", "centrosymmetric"] if x0 == 0 else ["centrosymmetric"])


def test_core_refuses_a_larger_part_by_its_own_size():
    img = np.zeros((40, 2100), np.uint8)
    img[10:31, 20:2069] = 200
    with pytest.raises(LirsError, match=r"2049x21 px, larger than the core's MAX_W x MAX_H = 2048x2048"):
        engines.measure_image(img, LirsConfig(min_area=0), "fixed", roi=True)
    with pytest.raises(LirsError, match=r"^the image is 2100x40 px, larger than the core's MAX_W x MAX_H"):
        engines.measure_image(img, LirsConfig(min_area=0), "fixed")


# --- the overlay ---------------------------------------------------------------------------------------------

def test_overlay_draws_every_part_and_marks_the_untrusted_one():
    img = render(Scene(700, 420, [Placement("key", 220, 210, 30, 250), Placement("plate", 640, 210, 90, 250)]))[0]
    cut, good = sorted(M.measure_image(img, CFG), key=lambda o: -o["bbox"][0])
    assert M.full_answer(good) and cut["status"] == ["border"]
    out = overlay.draw(img, [good, cut])
    assert out.shape == img.shape + (3,)
    x0, y0, x1, y1 = good["bbox"]
    assert tuple(out[y0, (x0 + x1) // 2]) == overlay.BOX and tuple(out[y1, x0]) == overlay.BOX
    cx, cy = good["centroid"]
    assert tuple(out[round(cy), round(cx)]) == overlay.CENTROID
    # along the direction arrow and along the separation line (anti-aliased), beyond the centroid's dot
    for deg, colour in ((good["direction_deg"], overlay.ARROW), (good["lirs"]["line_deg"], overlay.LINE)):
        x, y = cx + 30 * math.cos(math.radians(deg)), cy - 30 * math.sin(math.radians(deg))
        assert np.abs(out[round(y), round(x)].astype(int) - colour).max() < 80, deg
    x0, y0, x1, y1 = cut["bbox"]
    assert tuple(out[y0 + 1, (x0 + x1) // 2]) == overlay.UNTRUSTED           # the thick box
    for obj, tinted in ((cut, True), (good, False)):
        x0, y0, x1, y1 = obj["bbox"]
        ys, xs = np.nonzero(img[y0 + 5:y1 - 4, x0 + 5:x1 - 4] == 30)       # background inside the box
        b, g, r = (int(v) for v in out[y0 + 5 + ys[0], x0 + 5 + xs[0]])
        assert (r > g + 40 and r > b + 40) if tinted else (b == g == r == 30)
