# SPDX-License-Identifier: Apache-2.0
"""Camera model of the work plane (lirs.camera) against OpenCV and first principles."""

import math

import cv2
import numpy as np
import pytest

from lirs.camera import (CameraPose, aimed_at, chessboard, image_to_plane, pixel_scale, plane_to_image, project,
                         rotation)
from lirs.errors import LirsError
from lirs.scene import render_chessboard

POSES = [CameraPose(alpha_deg=7.0, beta_deg=-4.0, gamma_deg=12.0, tx=3.0, ty=-8.0),
         CameraPose(alpha_deg=-15.0, beta_deg=10.0, gamma_deg=-100.0, tz=-400.0, u0=790.0, v0=640.0)]


def axis_rotation(axis, deg):
    v = np.zeros(3)
    v[axis] = math.radians(deg)
    return cv2.Rodrigues(v)[0]


@pytest.mark.parametrize("pose", POSES)
def test_rotation_is_rz_ry_rx(pose):
    want = axis_rotation(2, pose.gamma_deg) @ axis_rotation(1, pose.beta_deg) @ axis_rotation(0, pose.alpha_deg)
    assert np.abs(rotation(pose) - want).max() < 1e-12


@pytest.mark.parametrize("pose", POSES)
def test_projection_matches_opencv(pose):
    xy = np.random.default_rng(1).uniform(-60, 60, (50, 2))
    r = rotation(pose)
    k = np.array([[pose.f_mm / pose.pixel_mm, 0, pose.u0], [0, pose.f_mm / pose.pixel_mm, pose.v0], [0, 0, 1]])
    t = -r @ np.array([pose.tx, pose.ty, pose.tz])
    want, _ = cv2.projectPoints(np.c_[xy, np.zeros(50)], cv2.Rodrigues(r)[0], t, k, None)
    assert np.abs(project(pose, xy) - want.reshape(-1, 2)).max() < 1e-7
    # Eq. 13-14 written out: Z_c (u, v, 1) = K R (X_w - t).
    xc = (r @ (np.c_[xy, np.zeros(50)] - [pose.tx, pose.ty, pose.tz]).T).T
    uv = (k @ xc.T).T
    assert np.abs(project(pose, xy) - uv[:, :2] / uv[:, 2:]).max() < 1e-9
    assert np.abs(image_to_plane(pose, project(pose, xy)) - xy).max() < 1e-9


def test_ideal_pose_images_the_plane_at_a_tenth_of_a_millimetre():
    pose = CameraPose()
    h = plane_to_image(pose)
    assert np.abs(h / h[2, 2] - np.array([[10, 0, 813.5], [0, 10, 617.5], [0, 0, 1]])).max() < 1e-9
    assert pixel_scale(pose, (50.0, -20.0)) == pytest.approx(10.0)
    assert project(pose, [(1.0, 2.0)])[0] == pytest.approx([823.5, 637.5])


def test_tilt_moves_the_view_and_aiming_recentres_it():
    pose = CameraPose(alpha_deg=10.0)
    assert project(pose, [(0, 0)])[0][1] == pytest.approx(617.5 - 2727.27 * math.tan(math.radians(10)), abs=0.1)
    aimed = aimed_at(pose, 5.0, -3.0)
    assert project(aimed, [(5.0, -3.0)])[0] == pytest.approx([813.5, 617.5], abs=1e-9)
    assert aimed.tz == pose.tz
    # Rotation about the optical axis turns the image about the principal point.
    turned = aimed_at(CameraPose(alpha_deg=10.0, gamma_deg=30.0), 5.0, -3.0)
    d0 = project(aimed, [(15.0, -3.0)])[0] - (813.5, 617.5)
    d1 = project(turned, [(15.0, -3.0)])[0] - (813.5, 617.5)
    assert math.degrees(math.atan2(d1[1], d1[0]) - math.atan2(d0[1], d0[0])) == pytest.approx(30.0, abs=1e-9)


def test_points_behind_the_camera_and_bad_poses_raise():
    with pytest.raises(LirsError):
        project(CameraPose(tz=50.0), [(0, 0)])
    with pytest.raises(LirsError):
        CameraPose(f_mm=0)
    with pytest.raises(LirsError):
        CameraPose.from_dict({"focal": 12})
    with pytest.raises(LirsError):
        CameraPose(alpha_deg=float("nan"))


def test_chessboard_corners_are_found_where_the_model_puts_them():
    pose = aimed_at(CameraPose(alpha_deg=9.0, beta_deg=-6.0, gamma_deg=4.0))
    rings, corners = chessboard(pose, 9, 6, 10.0)
    assert len(rings) == 1 + 35 and corners.shape == (54, 2)
    grid = np.array([(c, r) for r in range(6) for c in range(9)], float) * 10.0 - (40.0, 25.0)
    assert np.abs(corners - project(pose, grid)).max() < 1e-9
    img, truth = render_chessboard(pose, (9, 6), 10.0)
    found, pts = cv2.findChessboardCorners(img, (9, 6))
    assert found
    pts = pts.reshape(-1, 2)
    if np.linalg.norm(pts[0] - corners[0]) > np.linalg.norm(pts[0] - corners[-1]):
        pts = pts[::-1]                                         # OpenCV may start from either end
    assert np.abs(pts - corners).max() < 1.0
    assert truth["chessboard"]["corners_px"] == corners.tolist()
