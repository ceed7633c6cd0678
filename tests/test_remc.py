# SPDX-License-Identifier: Apache-2.0
"""REMC correction matrix (lirs.remc), its calibration, and the camera-pose error model (lirs.pose_error)."""

import argparse
import json
import math

import numpy as np
import pytest

from lirs import remc
from lirs.camera import plane_to_image, project
from lirs.commands import calibrate as calibrate_cmd
from lirs.errors import LirsError
from lirs.pose_error import direction_error, fig12, table1, tilted_camera
from lirs.scene import render_chessboard

PAPER_A = [[4.5985, 0.0779219, -1904.15], [0.0572827, 4.58486, -2660.6], [2.07701e-5, 4.75542e-5, 1.0]]


@pytest.fixture(scope="module")
def tilted():
    """A camera tilted by (9, -7) degrees, its noisy chessboard image and the calibration from it."""
    pose = tilted_camera(9.0, -7.0, gamma_deg=5.0)
    img, truth = render_chessboard(pose, (9, 6), 10.0, noise_sigma=1.0, blur_sigma=0.7, seed=3)
    a, info = remc.calibrate(img, (9, 6))
    return pose, img, a, info


def test_calibration_recovers_the_camera_homography(tilted):
    pose, _, a, info = tilted
    assert info["corners"] == 54 and info["rms_px"] < 0.05 and info["max_px"] < 0.1
    assert a[2, 2] == 1.0
    # A composed with the true plane-to-image map must be a similarity of the work plane (perspective removed).
    xy = np.random.default_rng(0).uniform(-60.0, 60.0, (300, 2))
    z = np.stack(remc.apply(a, *project(pose, xy).T), axis=1) @ [1, 1j]
    w = xy @ [1, 1j]
    zc, wc = z - z.mean(), w - w.mean()
    s = (zc * np.conj(wc)).sum() / (np.abs(wc) ** 2).sum()
    assert np.abs(zc - s * wc).max() < 0.05
    m = a @ plane_to_image(pose)
    assert np.abs(m[2, :2] / m[2, 2]).max() < 1e-5
    # Corrected coordinates stay in pixel units about the image centre: centre fixed, area scale 1.
    c = (813.5, 617.5)
    assert np.hypot(*(np.array(remc.apply(a, *c)) - c)) < 0.1
    assert remc.jacobian(a, *c) == pytest.approx(1.0, abs=1e-6)
    assert abs(s) == pytest.approx(info["square_px"] / 10.0, rel=1e-3)


def test_jacobian_is_the_area_scale_of_the_mapping():
    a = remc.check_matrix(PAPER_A)
    u, v, h = 700.0, 450.0, 1e-3
    du = (np.array(remc.apply(a, u + h, v)) - remc.apply(a, u - h, v)) / (2 * h)
    dv = (np.array(remc.apply(a, u, v + h)) - remc.apply(a, u, v - h)) / (2 * h)
    assert remc.jacobian(a, u, v) == pytest.approx(du[0] * dv[1] - du[1] * dv[0], rel=1e-6)


def test_matrix_json_round_trip_and_normalisation(tmp_path):
    path = tmp_path / "a.json"
    remc.save_matrix(path, 2.5 * np.array(PAPER_A), {"note": "paper eq. 34"})
    a = remc.load_matrix(path)
    assert np.allclose(a, PAPER_A, rtol=1e-12) and a[2, 2] == 1.0
    assert json.loads(path.read_text())["info"] == {"note": "paper eq. 34"}
    (tmp_path / "bare.json").write_text(json.dumps(PAPER_A))
    assert np.allclose(remc.load_matrix(tmp_path / "bare.json"), PAPER_A)


@pytest.mark.parametrize("text", [
    "{broken", json.dumps({"info": {}}), json.dumps([[1, 0], [0, 1]]), json.dumps([[1, 0, 0], [0, 1, 0], ["a", 0, 1]]),
    '[[1, 0, 0], [0, NaN, 0], [0, 0, 1]]', json.dumps([[1, 0, 0], [0, 1, 0], [0, 0, 0]]),
    json.dumps([[1, 2, 3], [2, 4, 6], [0, 0, 1]]), json.dumps([[1, 0, 0], [0, 1e-9, 0], [0, 0, 1]])])
def test_invalid_matrices_raise(tmp_path, text):
    path = tmp_path / "m.json"
    path.write_text(text)
    with pytest.raises(LirsError):
        remc.load_matrix(path)


def test_apply_refuses_pixels_beyond_the_horizon():
    a = np.array([[1, 0, 0], [0, 1, 0], [-1e-3, 0, 1]], float)
    remc.apply(a, 999.0, 0.0)
    with pytest.raises(LirsError):
        remc.apply(a, np.array([10.0, 1000.0]), np.zeros(2))


def test_calibration_errors(tilted):
    _, img, _, _ = tilted
    with pytest.raises(LirsError, match="8x6"):
        remc.calibrate(img, (8, 6))
    with pytest.raises(LirsError):
        remc.calibrate(np.full((300, 400), 128, np.uint8), (9, 6))
    with pytest.raises(LirsError, match="3x3"):         # a sub-board of the real one is not accepted
        remc.calibrate(img, (3, 3))
    with pytest.raises(LirsError):
        remc.calibrate(img, (1, 6))


def test_calibrate_command(tmp_path, tilted, capsys):
    import cv2

    _, img, a, _ = tilted
    cv2.imwrite(str(tmp_path / "board.png"), img)
    parser = argparse.ArgumentParser()
    calibrate_cmd.register(parser.add_subparsers())
    args = parser.parse_args(["calibrate", str(tmp_path / "board.png"), "--pattern", "9x6",
                              "--out", str(tmp_path / "remc.json")])
    assert args.func(args) == 0
    assert np.allclose(remc.load_matrix(tmp_path / "remc.json"), a)
    assert "reprojection error rms" in capsys.readouterr().out
    for bad in (["--pattern", "9by6"], ["--pattern", "7x4"]):
        args = parser.parse_args(["calibrate", str(tmp_path / "board.png"), *bad])
        with pytest.raises(LirsError):
            args.func(args)
    args = parser.parse_args(["calibrate", str(tmp_path / "missing.png")])
    with pytest.raises(LirsError):
        args.func(args)


def test_direction_error_model():
    ideal = tilted_camera(0.0, 0.0)
    xs = np.linspace(-80, 80, 9)
    assert all(np.abs(e).max() < 1e-9 for e in fig12(ideal, xs).values())
    # At the aimed point a tilt about X foreshortens image y by cos(alpha) (first order: a short vector).
    angles = np.arange(0.0, 360.0, 15.0)
    err = direction_error(tilted_camera(10.0, 0.0), np.zeros((len(angles), 2)), angles, length=1e-4)
    want = np.degrees(np.arctan2(math.cos(math.radians(10)) * np.sin(np.radians(angles)), np.cos(np.radians(angles))))
    assert np.abs(err - ((want - angles + 180) % 360 - 180)).max() < 1e-6
    # A vector sliding along its own line keeps its image direction; sliding sideways changes it (Fig. 12).
    pose = tilted_camera(8.0, 8.0)
    t = np.radians(30.0)
    along = np.c_[np.linspace(-50, 50, 5) * math.cos(t), np.linspace(-50, 50, 5) * -math.sin(t)]
    assert np.ptp(direction_error(pose, along, 30.0)) < 1e-9
    assert np.ptp(fig12(pose, xs)[30.0]) > 1.0
    # Rotating the camera about its optical axis shifts every direction by the same amount.
    turned = direction_error(tilted_camera(8.0, 8.0, gamma_deg=20.0), np.zeros((len(angles), 2)), angles)
    plain = direction_error(pose, np.zeros((len(angles), 2)), angles)
    assert np.ptp(((turned - plain) + 180) % 360 - 180) < 1e-9


def test_remc_removes_the_rotation_error_of_a_tilted_camera():
    rows, info = table1(tilted_camera(8.0, 8.0), angles=(60.0, 150.0, 240.0))
    assert max(abs(r["error"]) for r in rows) > 1.0
    assert max(abs(r["corrected_error"]) for r in rows) < 0.1
    assert info["rms_px"] < 0.05
