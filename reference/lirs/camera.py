# SPDX-License-Identifier: Apache-2.0
"""Pinhole camera over the work plane (paper eq. 13-17, with proper rotation matrices).

World frame: the work plane is Z_w = 0, with X_w to the right and Y_w down as the ideal (perpendicular) camera
sees them and Z_w pointing away from the camera, in millimetres. The camera centre is (tx, ty, tz), so tz < 0
puts it above the plane. Camera coordinates are X_c = R (X_w - t) with R = Rz(gamma) Ry(beta) Rx(alpha), and
pixels are Z_c (u, v, 1) = K X_c with K = [[f/dx, 0, u0], [0, f/dy, v0], [0, 0, 1]] (square pixels here).
At the ideal pose (all angles 0) the default distance images the plane at 0.1 mm per pixel, origin at the
image centre.
"""

import math
from dataclasses import asdict, dataclass, fields, replace

import numpy as np

from .errors import LirsError


@dataclass
class CameraPose:
    f_mm: float = 12.0
    pixel_mm: float = 0.0044
    width: int = 1628
    height: int = 1236
    u0: float = None              # principal point; None = image centre
    v0: float = None
    alpha_deg: float = 0.0        # rotation about X (tilt of the optical axis towards Y)
    beta_deg: float = 0.0         # rotation about Y
    gamma_deg: float = 0.0        # rotation about the optical axis
    tx: float = 0.0
    ty: float = 0.0
    tz: float = -0.1 * 12.0 / 0.0044    # 272.7 mm above the plane: 0.1 mm/px at the ideal pose

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if v is not None and not (isinstance(v, (int, float)) and math.isfinite(v)):
                raise LirsError(f"camera {f.name} must be a finite number, not {v!r}")
        if self.f_mm <= 0 or self.pixel_mm <= 0 or self.width <= 0 or self.height <= 0:
            raise LirsError("camera focal length, pixel pitch and image size must be positive")
        if self.u0 is None:
            self.u0 = (self.width - 1) / 2.0
        if self.v0 is None:
            self.v0 = (self.height - 1) / 2.0

    def to_dict(self):
        return asdict(self)

    @classmethod
    def from_dict(cls, d):
        if not isinstance(d, dict):
            raise LirsError("camera must be a JSON object")
        unknown = set(d) - {f.name for f in fields(cls)}
        if unknown:
            raise LirsError(f"unknown camera keys: {', '.join(sorted(unknown))}")
        return cls(**d)


def rotation(pose):
    """R = Rz(gamma) Ry(beta) Rx(alpha), the world-to-camera rotation of eq. 14."""
    a, b, g = (math.radians(v) for v in (pose.alpha_deg, pose.beta_deg, pose.gamma_deg))
    rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
    ry = np.array([[math.cos(b), 0, math.sin(b)], [0, 1, 0], [-math.sin(b), 0, math.cos(b)]])
    rz = np.array([[math.cos(g), -math.sin(g), 0], [math.sin(g), math.cos(g), 0], [0, 0, 1]])
    return rz @ ry @ rx


def intrinsics(pose):
    k = pose.f_mm / pose.pixel_mm
    return np.array([[k, 0.0, pose.u0], [0.0, k, pose.v0], [0.0, 0.0, 1.0]])


MIN_AXIS_COS = math.cos(math.radians(89.0))


def aimed_at(pose, x=0.0, y=0.0):
    """The pose moved parallel to the plane (same tz) so that its optical axis meets the plane at (x, y)."""
    d = rotation(pose)[2]                     # optical axis in world coordinates (third row of R)
    # nearer the horizon the camera stands so far away that the parts shrink to nothing (and cos(90) is not 0)
    if d[2] <= MIN_AXIS_COS:
        raise LirsError("the optical axis does not point at the work plane (tilt it less than 89 degrees "
                        "from the plane's normal)")
    s = -pose.tz / d[2]
    return replace(pose, tx=x - s * d[0], ty=y - s * d[1])


def plane_to_image(pose):
    """3x3 homography from work-plane (X_w, Y_w) in mm to pixel (u, v): K [r1 r2 -R t]."""
    r = rotation(pose)
    t = np.array([pose.tx, pose.ty, pose.tz])
    return intrinsics(pose) @ np.column_stack([r[:, 0], r[:, 1], -r @ t])


def apply_homography(h, xy):
    """Map (n, 2) points through the homography h; every point must stay in front (w > 0)."""
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    p = xy @ h[:, :2].T + h[:, 2]
    if np.any(p[:, 2] <= 0):
        raise LirsError("a point maps to or beyond the horizon (w <= 0)")
    return p[:, :2] / p[:, 2:]


def project(pose, xy):
    """Pixel coordinates (n, 2) of work-plane points (n, 2) in mm."""
    return apply_homography(plane_to_image(pose), xy)


def image_to_plane(pose, uv):
    """Work-plane points (n, 2) in mm seen at pixels uv (n, 2)."""
    return apply_homography(np.linalg.inv(plane_to_image(pose)), uv)


def homography_jacobian(h, x, y):
    """(image point, 2x2 Jacobian) of the homography h at (x, y)."""
    p = h @ np.array([x, y, 1.0])
    q = p[:2] / p[2]
    return q, (h[:2, :2] - np.outer(q, h[2, :2])) / p[2]


def pixel_scale(pose, xy):
    """Largest stretch (pixels per mm) of the plane-to-image map at the work-plane point xy."""
    _, jac = homography_jacobian(plane_to_image(pose), *xy)
    return float(np.linalg.svd(jac, compute_uv=False)[0])


def chessboard(pose, cols, rows, square_mm, center=(0.0, 0.0)):
    """A chessboard with cols x rows inner corners printed on white paper lying on the work plane.

    Returns (rings, corners): image-space rings of the paper (outer, one square of white margin all round) and
    of the black squares (holes), and the exact pixel positions (cols*rows, 2) of the inner corners in
    OpenCV order (row by row). Rendered as one bright part, the paper shows white squares on black ones.
    """
    if cols < 2 or rows < 2 or not square_mm > 0:
        raise LirsError("a chessboard needs at least 2 x 2 inner corners and a positive square size")
    cx, cy = center
    x0 = cx - (cols + 1) / 2 * square_mm          # outer corner of the squared area
    y0 = cy - (rows + 1) / 2 * square_mm
    paper = np.array([[-1, -1], [cols + 2, -1], [cols + 2, rows + 2], [-1, rows + 2]], dtype=np.float64)
    unit = np.array([[0, 0], [0, 1], [1, 1], [1, 0]], dtype=np.float64)   # opposite turn to the paper
    squares = [unit + (i, j) for j in range(rows + 1) for i in range(cols + 1) if (i + j) % 2 == 0]
    rings = [project(pose, (x0, y0) + square_mm * r) for r in [paper] + squares]
    gi, gj = np.meshgrid(np.arange(1, cols + 1), np.arange(1, rows + 1))
    corners = project(pose, (x0, y0) + square_mm * np.c_[gi.ravel(), gj.ravel()])
    return rings, corners
