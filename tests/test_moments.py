# SPDX-License-Identifier: Apache-2.0
"""Moments against OpenCV as a peer, and the orientation quantities against exact geometry."""

import math

import cv2
import numpy as np
import pytest

from lirs import moments as mom
from lirs import raster
from lirs.angles import angle_diff


@pytest.mark.parametrize("h,w,density", [(1, 1, 1.0), (7, 5, 0.5), (64, 80, 0.3), (300, 200, 0.7), (1236, 1628, 0.5)])
def test_binary_moments_equal_opencv_exactly(h, w, density):
    b = np.random.default_rng(h * w).random((h, w)) < density
    ours = mom.raw_moments(b)
    ref = cv2.moments(b.astype(np.uint8), binaryImage=True)
    assert all(isinstance(ours[k], int) for k in mom.NAMES)
    assert {k: ours[k] for k in mom.NAMES} == {k: ref[k] for k in mom.NAMES}


def test_roi_moments_are_full_image_moments():
    rng = np.random.default_rng(5)
    img = np.zeros((240, 320), bool)
    img[37:151, 101:233] = rng.random((114, 132)) < 0.4
    full = cv2.moments(img.astype(np.uint8), binaryImage=True)
    roi = mom.raw_moments(img[37:151, 101:233], x0=101, y0=37)
    assert {k: roi[k] for k in mom.NAMES} == {k: full[k] for k in mom.NAMES}


def test_gray_weights_match_opencv_and_points():
    w = np.random.default_rng(2).random((90, 130))
    ours = mom.raw_moments(w, 11, 4)
    ref = cv2.moments(np.pad(w, ((4, 0), (11, 0))), binaryImage=False)
    ys, xs = np.nonzero(w >= 0)
    pts = mom.raw_moments_points(xs + 11.0, ys + 4.0, w[ys, xs])
    for k in mom.NAMES:
        assert ours[k] == pytest.approx(ref[k], rel=1e-9)
        assert pts[k] == pytest.approx(ours[k], rel=1e-12)


def test_central_moments_match_opencv():
    b = np.zeros((400, 500), np.uint8)
    cv2.ellipse(b, (310, 190), (150, 60), 25, 0, 360, 1, -1)
    cv2.circle(b, (360, 180), 20, 0, -1)
    mu = mom.central_moments(mom.raw_moments(b))
    ref = cv2.moments(b, binaryImage=True)
    for k in ("mu20", "mu11", "mu02", "mu30", "mu21", "mu12", "mu03"):
        assert mu[k] == pytest.approx(ref[k], rel=1e-9, abs=1e-6 * ref["mu20"])


def _rotated_rectangle(phi_deg, w=240, h=60, size=400):
    """Mask of a w x h rectangle whose long side has the screen angle phi (exact coverage >= 1/2)."""
    a = math.radians(phi_deg)
    c = np.array([200.3, 199.6])
    ux, uy = np.array([math.cos(a), -math.sin(a)]), np.array([math.sin(a), math.cos(a)])
    corners = np.array([c + sx * w / 2 * ux + sy * h / 2 * uy for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))])
    return raster.coverage([corners], size, size) >= 0.5


@pytest.mark.parametrize("phi", [0.0, 17.0, 63.5, 90.0, 131.0, 179.0])
def test_axis_is_the_long_side_in_screen_convention(phi):
    mu = mom.central_moments(mom.raw_moments(_rotated_rectangle(phi)))
    assert abs(angle_diff(mom.axis_deg(mu), phi, 180.0)) < 0.05      # binary discretisation
    assert 0.0 <= mom.axis_deg(mu) < 180.0
    # A w x h rectangle has mu20 : mu02 = w^2 : h^2 along its axes.
    assert mom.anisotropy(mu) == pytest.approx((240 ** 2 - 60 ** 2) / (240 ** 2 + 60 ** 2), abs=1e-3)


def test_quarter_turns_rotate_axis_and_c21():
    img = np.zeros((300, 300), np.uint8)
    cv2.fillPoly(img, [np.array([[60, 200], [250, 220], [90, 60]], np.int32)], 1)
    cv2.circle(img, (120, 170), 25, 0, -1)
    base = mom.central_moments(mom.raw_moments(img.view(bool)))
    # np.rot90 turns the array counterclockwise on the screen.
    for k in (1, 2, 3):
        mu = mom.central_moments(mom.raw_moments(np.rot90(img, k).view(bool)))
        assert angle_diff(mom.axis_deg(mu), mom.axis_deg(base) + 90 * k, 180.0) == pytest.approx(0, abs=1e-9)
        assert angle_diff(mom.c21_deg(mu), mom.c21_deg(base) + 90 * k) == pytest.approx(0, abs=1e-9)
    # Mirroring the columns maps a screen angle s to 180 - s.
    mu = mom.central_moments(mom.raw_moments(img[:, ::-1].view(bool)))
    assert angle_diff(mom.c21_deg(mu), 180.0 - mom.c21_deg(base)) == pytest.approx(0, abs=1e-9)
    assert angle_diff(mom.axis_deg(mu), 180.0 - mom.axis_deg(base), 180.0) == pytest.approx(0, abs=1e-9)


def test_isotropic_disc():
    img = np.zeros((200, 200), np.uint8)
    cv2.circle(img, (100, 100), 80, 1, -1)
    assert mom.anisotropy(mom.central_moments(mom.raw_moments(img.view(bool)))) < 1e-3
