# SPDX-License-Identifier: Apache-2.0
"""REMC in the fixed model (SPEC 4.10): the identity is REMC off, the corrected path follows the float
REMC through tilted cameras, and parts beyond the correction's range are flagged and measured uncorrected."""

import numpy as np
import pytest

from lirs import engines, measure, remc
from lirs.angles import angle_diff
from lirs.config import LirsConfig
from lirs.errors import LirsError
from lirs.fixed import remc as fixed_remc
from lirs.fixed.cases import frame_events
from lirs.fixed.layout import FLAGS
from lirs.fixed.params import Params
from lirs.fixed.post import unpack
from lirs.pose_error import tilted_camera
from lirs.scene import Placement, Scene, render, render_chessboard
from lirs.shapes import SHAPE_NAMES, SHAPE_SYMMETRY

CFG = LirsConfig()
TILTS = ((8.0, 8.0), (12.0, -6.0), (15.0, 15.0))
# fixed against float REMC, degrees (worst here 0.0023): a pixel within ~1e-4 px of the separation line
# can fall on the other side (the line's coefficients are rounded); on a part of ~8000 px that moves the
# direction by ~0.01
DIRECTION_TOL = 0.02


@pytest.fixture(scope="module")
def cameras():
    """Per tilt: the camera and the matrix the core holds (calibrated, then rounded to the registers)."""
    out = {}
    for tilt in TILTS:
        pose = tilted_camera(*tilt)
        board, _ = render_chessboard(pose, (9, 6), 10.0, blur_sigma=0.7)
        a, _ = remc.calibrate(board, (9, 6))
        out[tilt] = pose, remc.from_registers(remc.to_registers(a, pose.width, pose.height))
    return out


def records(frames, regs, params):
    """Record fields of every frame, all with the same registers."""
    words, _ = engines.run_events("fixed", [ev for img in frames for ev in frame_events(img, regs)], params)
    return [unpack(w) for w in words]


def plates(n=3, seed=0):
    rng = np.random.default_rng(seed)
    return [render(Scene(400, 300, [Placement(SHAPE_NAMES[int(rng.integers(len(SHAPE_NAMES)))], 200 + rng.uniform(-9, 9),
                                              150 + rng.uniform(-9, 9), float(rng.uniform(0, 360)), 200.0)]))[0]
            for _ in range(n)]


def test_identity_is_remc_off():
    frames = plates()
    identity = {"REMC_" + k: v for k, v in fixed_remc.IDENTITY.items()}
    off = records(frames, {}, Params())
    assert records(frames, identity, Params(REMC=1)) == off
    # a core built without REMC has no such registers: writes to them change nothing
    tilt = remc.to_registers([[1.01, 0.02, 3.0], [-0.01, 0.99, -2.0], [2e-5, -3e-5, 1.0]], 400, 300)
    assert records(frames, tilt, Params()) == off
    on = records(frames, tilt, Params(REMC=1))
    assert [r["m00"] for r in on] == [r["m00"] for r in off]          # the moments stay the pixels'
    assert all(a["direction"] != b["direction"] for a, b in zip(on, off))


@pytest.mark.parametrize("tilt", TILTS)
def test_fixed_remc_matches_float_remc(cameras, tilt):
    """Every library shape, at two sizes and two poses, through the tilted camera (SPEC 8)."""
    pose, a = cameras[tilt]
    rng = np.random.default_rng(int(tilt[0] * 100 + tilt[1]))
    worst = 0.0
    for name in SHAPE_NAMES:
        for size in (15.0, 45.0):                      # mm: about 150 and 450 px
            x, y = rng.uniform(-25, 25, 2)
            scene = Scene(pose.width, pose.height, [Placement(name, x, y, float(rng.uniform(0, 360)), size)],
                          camera=pose, blur_sigma=0.7)
            img, _ = render(scene)
            (fl,) = measure.measure_image(img, CFG, remc=a)
            (fx,) = engines.measure_image(img, CFG, "fixed", remc=a)
            assert fx["bbox"] == fl["bbox"] and set(fx["status"]) == set(fl["status"])
            # the series' truncation (SPEC 8): worst 0.016 px and 0.012 degree, at (15, 15) on 450 px parts
            assert fx["centroid"] == pytest.approx(fl["centroid"], abs=0.03)
            if "isotropic" not in fx["status"]:
                assert abs(angle_diff(fx["axis_deg"], fl["axis_deg"], 180.0)) < 0.02
            if SHAPE_SYMMETRY[name] == "none":
                assert set(fx["status"]) <= {"border"} and fx["lirs"]["n"] == fl["lirs"]["n"]
                err = abs(angle_diff(fx["direction_deg"], fl["direction_deg"]))
                assert err < DIRECTION_TOL, (name, size)
                worst = max(worst, err)
    assert worst > 0.0                                  # the correction ran


def test_correction_removes_the_tilt_bias(cameras):
    """Ground truth: rotations measured through the (15, 15) camera against its pose at 0 degrees."""
    pose, a = cameras[(15.0, 15.0)]

    def direction(angle, corrected):
        img, _ = render(Scene(pose.width, pose.height, [Placement("plate", 5.0, -3.0, angle, 42.0)],
                              camera=pose, blur_sigma=0.7))
        (obj,) = engines.measure_image(img, CFG, "fixed", remc=a if corrected else None)
        return obj["direction_deg"]

    for corrected, bound in ((False, 1.0), (True, 0.07)):
        ref = direction(0.0, corrected)
        errs = [abs(angle_diff(direction(t, corrected) - ref, t)) for t in (35.0, 120.0, 230.0, 300.0)]
        assert (max(errs) < bound) == corrected, errs


def test_parts_beyond_the_range_are_flagged_and_uncorrected():
    frames = plates(2, seed=4)
    off = records(frames, {}, Params())
    bit = 1 << FLAGS["remc_range"]
    # w = 1 - 0.0045 u falls below 1/4 at u = 167, left of the parts; a31 = -2^-9 spreads e beyond 1/8
    for a31 in (-0.0045 / 2, -2.0 ** -9):
        regs = {"REMC_A31": round(a31 * 2 ** 40) & 0xFFFFFFFF}
        got = records(frames, regs, Params(REMC=1))
        assert [r["flags"] for r in got] == [r["flags"] | bit for r in off]
        assert [dict(r, flags=0) for r in got] == [dict(r, flags=0) for r in off]


def test_extreme_frame_stays_within_widths():
    """The largest frame, a part across it and the strongest perspective the series takes: every
    check_width of SPEC 4.10 holds."""
    p = Params(MAX_W=4096, MAX_H=4096, MAX_RUNS=65535, REMC=1)
    img = np.zeros((4096, 4096), np.uint8)
    img[1:4095, 1:4095] = 255
    img[1:2000, 1:1000] = 0                              # not centrosymmetric
    a31 = 2.0 ** -17                                     # |g^_1| + |g^_2| = 1/16 with s = 12
    regs = {"REMC_A31": round(a31 * 2 ** 40), "REMC_A32": round(-a31 * 2 ** 40) & 0xFFFFFFFF,
            "REMC_A11": (7 << 28) + 12345, "REMC_A13": (-(1 << 31)) & 0xFFFFFFFF}
    (rec,) = records([img], regs, p)
    assert not rec["flags"] & (1 << FLAGS["remc_range"]) and rec["n_used"] >= 1


def test_registers_refuse_matrices_beyond_the_core():
    with pytest.raises(LirsError, match="outside the core's range"):
        remc.to_registers([[1, 0, 0], [0, 1, 0], [0.01, 0, 1]], 100, 100)
    with pytest.raises(LirsError, match="w = .* < 1/4 inside the 1628x1236 frame"):
        remc.to_registers([[1, 0, 0], [0, 1, 0], [-0.0005, 0, 1]], 1628, 1236)
    a = np.array([[1.02, -0.03, 5.5], [0.01, 0.97, -4.25], [3e-5, -5e-5, 1.0]])
    assert remc.from_registers(remc.to_registers(a, 1628, 1236)) == pytest.approx(a, rel=0, abs=2.0 ** -29)
    with pytest.raises(LirsError, match="built without REMC"):     # a core built with REMC = 0
        engines.measure_image(plates(1)[0], CFG, "fixed", params=Params(), remc=a)
