# SPDX-License-Identifier: Apache-2.0
"""The fixed model against the float reference on every library workpiece and on scenes of several (SPEC
section 8)."""

import numpy as np
import pytest

from lirs import engines, measure
from lirs.angles import angle_diff
from lirs.config import LirsConfig
from lirs.errors import LirsError
from lirs.preprocess import PreprocessConfig
from lirs.scene import Placement, Scene, render
from lirs.shapes import SHAPE_NAMES, get_shape

CFG = LirsConfig()
RNG = np.random.default_rng(2)
POSES = [(size, float(a), float(RNG.uniform(-0.5, 0.5)), float(RNG.uniform(-0.5, 0.5)))
         for size in (120, 420) for a in RNG.uniform(0, 360, 3)]


@pytest.mark.parametrize("name", SHAPE_NAMES)
def test_fixed_matches_float(name):
    symmetry = get_shape(name, 100).symmetry
    for size, angle, dx, dy in POSES:
        side = int(size * 1.3) + 20
        img, _ = render(Scene(side, side, [Placement(name, side / 2 + dx, side / 2 + dy, angle, size)]))
        (fl,) = measure.measure_image(img, CFG)
        (fx,) = engines.measure_image(img, CFG, "fixed")
        assert fx["moments"] == fl["moments"] and fx["bbox"] == fl["bbox"]
        assert fx["centroid"] == pytest.approx(fl["centroid"], abs=2 ** -17)       # SPEC 4.2: rounded to nearest
        if "isotropic" not in fx["status"]:
            assert abs(angle_diff(fx["axis_deg"], fl["axis_deg"], 180.0)) < 4e-5      # worst measured 1.4e-5
        if symmetry == "centro":
            assert "centrosymmetric" in fx["status"]
        elif symmetry == "kfold3":
            assert "isotropic" in fx["status"]
        else:
            assert fx["status"] == fl["status"] == []
            assert abs(angle_diff(fx["direction_deg"], fl["direction_deg"])) < 0.01   # SPEC 8; worst 0.0045
            assert fx["lirs"]["n"] == fl["lirs"]["n"]


def scene_of_several(rng, count, w=900, h=640):
    """count library parts at random poses on a grid, none touching another; noise as a camera gives."""
    cols = 4
    cell_w, cell_h = w // cols, h // ((count + cols - 1) // cols)
    placements = []
    for k in range(count):
        size = float(rng.uniform(0.45, 0.75) * min(cell_w, cell_h))
        cx = (k % cols + 0.5) * cell_w + rng.uniform(-0.1, 0.1) * cell_w
        cy = (k // cols + 0.5) * cell_h + rng.uniform(-0.1, 0.1) * cell_h
        placements.append(Placement(SHAPE_NAMES[int(rng.integers(len(SHAPE_NAMES)))], cx, cy,
                                    float(rng.uniform(0, 360)), size))
    return render(Scene(w, h, placements, noise_sigma=6.0, seed=int(rng.integers(1 << 30))))[0]


@pytest.mark.parametrize("seed", range(3))
def test_whole_image_part_list_matches_float(seed):
    """One frame for the whole image: the core's parts are the float reference's, one to one and in its
    order, with the same records as a frame per part (--roi)."""
    rng = np.random.default_rng(70 + seed)
    img = scene_of_several(rng, int(rng.integers(5, 13)))
    for pre in (PreprocessConfig(), PreprocessConfig(min_blob=400), PreprocessConfig(threshold="otsu"),
                PreprocessConfig(open_px=2, close_px=1), PreprocessConfig(denoise="median")):
        fl = measure.measure_image(img, CFG, pre=pre)
        fx = engines.measure_image(img, CFG, "fixed", pre)
        assert len(fx) == len(fl) >= 1
        for a, b in zip(fx, fl):
            assert a["bbox"] == b["bbox"] and a["moments"] == b["moments"] and a["status"] == b["status"]
            if a["direction_deg"] is not None:
                assert abs(angle_diff(a["direction_deg"], b["direction_deg"])) < 0.01
        roi = engines.measure_image(img, CFG, "fixed", pre, roi=True)
        for key in ("moments", "direction_deg", "status"):
            assert [o[key] for o in roi] == [o[key] for o in fx], key


def test_dark_parts_and_too_many_parts():
    rng = np.random.default_rng(9)
    img = 255 - scene_of_several(rng, 6)
    cfg = LirsConfig(polarity="dark", threshold=127)
    fl, fx = measure.measure_image(img, cfg), engines.measure_image(img, cfg, "fixed")
    assert [o["bbox"] for o in fx] == [o["bbox"] for o in fl] and len(fx) == 6
    img = scene_of_several(rng, 20, 1200, 900)
    with pytest.raises(LirsError, match=r"^the image holds 20 parts, more than the core's MAX_PARTS = 16; "
                                        r"measure it part by part \(--roi\)$"):
        engines.measure_image(img, CFG, "fixed")
    assert len(engines.measure_image(img, CFG, "fixed", roi=True)) == 20
