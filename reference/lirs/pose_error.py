# SPDX-License-Identifier: Apache-2.0
"""Rotation-angle error caused by a non-ideal camera pose (paper section 4), simulated with lirs.camera.

Fig. 12 / Fig. 13: a workpiece abstracted as a vector PQ on the work plane; its measured direction is the
screen angle of the projected vector, its error the difference to the true direction (eq. 18-22 evaluated
numerically instead of through the closed form). Table 1: the paper's plate rendered through a tilted camera,
rotation angles measured against the reference pose at 0 degrees, without and with REMC (eq. 26-27).
"""

import numpy as np

from .angles import angle_diff, wrap360
from .camera import CameraPose, aimed_at, apply_homography, plane_to_image
from .config import LirsConfig
from .errors import LirsError
from .measure import measure_image
from .remc import calibrate
from .scene import Placement, Scene, render, render_chessboard

FIG12_ANGLES = (30.0, 60.0, 120.0, 150.0)
FIG13_POSES = ((5.0, 0.0), (0.0, 5.0), (8.0, 8.0), (12.0, -6.0))
TABLE1_ANGLES = (30.0, 60.0, 120.0, 150.0, 210.0, 240.0, 310.0, 330.0)
TABLE1_TILT = (8.0, 8.0)


def tilted_camera(alpha_deg, beta_deg, **kw):
    """The default camera tilted by (alpha, beta) and still aimed at the work-plane origin."""
    return aimed_at(CameraPose(alpha_deg=alpha_deg, beta_deg=beta_deg, **kw))


def direction_error(pose, start, angle_deg, length=10.0):
    """Measured minus true direction (degrees) of work-plane vectors of `length` mm at angle_deg from start.

    start: (n, 2) points in mm; angle_deg: scalar or (n,) screen angles. Returns an (n,) array.
    """
    p = np.atleast_2d(np.asarray(start, dtype=np.float64))
    a = np.radians(np.broadcast_to(np.asarray(angle_deg, dtype=np.float64), p.shape[:1]))
    q = p + length * np.c_[np.cos(a), -np.sin(a)]     # the plane's y points down the screen
    h = plane_to_image(pose)
    d = apply_homography(h, q) - apply_homography(h, p)
    return angle_diff(np.degrees(np.arctan2(-d[:, 1], d[:, 0])), np.degrees(a))


def fig12(pose, xs=None, y=50.0, angles=FIG12_ANGLES):
    """Error of vectors at `angles` whose start point moves along the work-plane line y (x = xs, default
    -80..80 mm): {angle: (n,) array}."""
    xs = np.linspace(-80.0, 80.0, 161) if xs is None else np.asarray(xs, dtype=np.float64)
    start = np.c_[xs, np.full_like(xs, y)]
    return {a: direction_error(pose, start, a) for a in angles}


def fig13(poses=FIG13_POSES, angles=None, start=(0.0, 0.0)):
    """Error of a vector turning about its start point (angles default 0..359), per (alpha, beta) pose:
    {(alpha, beta): (n,) array}."""
    angles = np.arange(360.0) if angles is None else np.asarray(angles, dtype=np.float64)
    p = np.tile(start, (len(angles), 1))
    return {ab: direction_error(tilted_camera(*ab), p, angles) for ab in poses}


def _direction(gray, cfg, mode, remc, engine):
    if engine == "float":
        objs = measure_image(gray, cfg, mode=mode, remc=remc)
    elif mode != "binary":
        raise LirsError(f"--mode {mode} needs --engine float, not {engine}")
    else:
        from . import engines            # the core engines load on demand
        objs = engines.measure_image(gray, cfg, engine, remc=remc)
    if len(objs) != 1 or objs[0]["direction_deg"] is None:
        raise LirsError(f"expected one measurable part, got {[o['status'] for o in objs]}")
    return objs[0]["direction_deg"]


def table1(pose, angles=TABLE1_ANGLES, size_mm=60.0, position=(0.0, 0.0), cfg=None, mode="binary",
           noise_sigma=0.0, blur_sigma=0.7, pattern=(9, 6), square_mm=10.0, engine="float"):
    """Rotation of the plate measured through `pose` without and with REMC, against the pose at 0 degrees,
    by the float reference or a core engine.

    The correction matrix is calibrated from a chessboard rendered through the same camera. Returns
    (rows, info): one dict per angle (ideal, measured, corrected and both errors) and the calibration info.
    """
    cfg = cfg or LirsConfig()
    look = dict(noise_sigma=noise_sigma, blur_sigma=blur_sigma)
    board, _ = render_chessboard(pose, pattern, square_mm, **look)
    a, info = calibrate(board, pattern)

    def measured(angle, seed):
        scene = Scene(pose.width, pose.height, [Placement("plate", *position, angle, size_mm)], camera=pose,
                      seed=seed, **look)
        gray, _ = render(scene)
        return _direction(gray, cfg, mode, None, engine), _direction(gray, cfg, mode, a, engine)

    ref_raw, ref_cor = measured(0.0, 0)
    rows = []
    for i, ang in enumerate(angles, 1):
        raw, cor = measured(ang, i)
        m, c = wrap360(raw - ref_raw), wrap360(cor - ref_cor)
        rows.append(dict(ideal=ang, measured=m, corrected=c, error=angle_diff(m, ang),
                         corrected_error=angle_diff(c, ang)))
    return rows, dict(info, matrix=a.tolist())
