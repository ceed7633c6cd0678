# SPDX-License-Identifier: Apache-2.0
"""The fixed model against the float reference on every library workpiece (SPEC section 8)."""

import numpy as np
import pytest

from lirs import engines, measure
from lirs.angles import angle_diff
from lirs.config import LirsConfig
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
