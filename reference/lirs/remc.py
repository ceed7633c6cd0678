# SPDX-License-Identifier: Apache-2.0
"""Rotation-angle error measurement correction (REMC, paper eq. 26-27).

The correction matrix A maps a pixel (u, v) to (u', v') = (a11 u + a12 v + a13, a21 u + a22 v + a23) / w with
w = a31 u + a32 v + a33: the homography that takes the image of the work plane back to a fronto-parallel view.
A is calibrated from a chessboard lying on the work plane and scaled so that, at the image centre, corrected
coordinates keep the image's position, orientation and area scale (they stay in pixel units).
"""

import math
from pathlib import Path

import cv2
import numpy as np

from . import jsonio
from .camera import homography_jacobian
from .errors import LirsError
from .fixed import remc as fx

MAX_CONDITION = 1e6      # of A in coordinates scaled to ~1 over a 1000-pixel image


def check_matrix(a):
    """A as a float 3x3 array normalised to a33 = 1, or LirsError if it is not a usable correction."""
    try:
        a = np.array(a, dtype=np.float64)
    except (TypeError, ValueError):
        raise LirsError("the correction matrix must be a 3x3 array of numbers") from None
    if a.shape != (3, 3):
        raise LirsError(f"the correction matrix must be 3x3, not {'x'.join(map(str, a.shape)) or 'a scalar'}")
    if not np.all(np.isfinite(a)):
        raise LirsError("the correction matrix contains non-finite numbers")
    if abs(a[2, 2]) <= 1e-12 * np.abs(a).max():
        raise LirsError("the correction matrix has a33 = 0 and cannot be normalised")
    a = a / a[2, 2]
    scale = np.diag([1e-3, 1e-3, 1.0])
    cond = np.linalg.cond(scale @ a @ np.linalg.inv(scale))
    if not cond < MAX_CONDITION:
        raise LirsError(f"the correction matrix is singular or ill-conditioned (condition number {cond:.3g})")
    return a


def save_matrix(path, a, info=None):
    a = check_matrix(a)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    jsonio.write(path, {"matrix": a.tolist(), "info": info or {}})


def load_matrix(path):
    """The normalised correction matrix stored by save_matrix (a bare 3x3 JSON list is accepted too)."""
    d = jsonio.load(path, "correction matrix")
    if isinstance(d, dict):
        if "matrix" not in d:
            raise LirsError(f"correction matrix {path} has no 'matrix' entry")
        d = d["matrix"]
    return check_matrix(d)


def apply(a, u, v):
    """Corrected coordinates (u', v') of pixels (u, v) (scalars or arrays)."""
    u, v = np.asarray(u, dtype=np.float64), np.asarray(v, dtype=np.float64)
    w = a[2, 0] * u + a[2, 1] * v + a[2, 2]
    if np.any(w <= 0):
        raise LirsError("the correction matrix sends some pixels beyond the horizon (w <= 0)")
    return (a[0, 0] * u + a[0, 1] * v + a[0, 2]) / w, (a[1, 0] * u + a[1, 1] * v + a[1, 2]) / w


def jacobian(a, u, v):
    """Area scale d(u', v') / d(u, v) of the correction at (u, v): det(A) / w^3."""
    w = a[2, 0] * np.asarray(u, dtype=np.float64) + a[2, 1] * np.asarray(v, dtype=np.float64) + a[2, 2]
    return np.linalg.det(a) / w ** 3


def _parse_pattern(pattern):
    try:
        cols, rows = (int(n) for n in pattern)
    except (TypeError, ValueError):
        raise LirsError(f"the pattern must be two inner-corner counts, not {pattern!r}") from None
    if cols < 2 or rows < 2:
        raise LirsError(f"a chessboard pattern needs at least 2x2 inner corners, not {cols}x{rows}")
    return cols, rows


def _detect(gray, size):
    found, corners = cv2.findChessboardCorners(gray, size, flags=0)
    if not found:
        # The sector-based detector copes with uneven lighting; the classic adaptive search can take
        # tens of seconds to give up on a full frame.
        found, corners = cv2.findChessboardCornersSB(gray, size)
    return corners if found else None


def _alternation(smooth, h, cells):
    """|q1 + q3 - q2 - q4| of the four quadrant gray levels around board points (c, r): large at X-corners."""
    offsets = 0.3 * np.array([(1, 1), (-1, -1), (1, -1), (-1, 1)])
    pts = np.concatenate([cells + o for o in offsets])
    uv = cv2.perspectiveTransform(pts[None].astype(np.float64), h)[0].astype(np.float32)
    q = cv2.remap(smooth, uv[:, :1], uv[:, 1:], cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT,
                  borderValue=np.nan).reshape(4, -1)
    return np.abs(q[0] + q[1] - q[2] - q[3])


def _board(cols, rows):
    """Inner-corner coordinates (c, r) in squares, in OpenCV's row-by-row order."""
    gi, gj = np.meshgrid(np.arange(cols, dtype=np.float64), np.arange(rows, dtype=np.float64))
    return np.c_[gi.ravel(), gj.ravel()]


def _grid_continues(smooth, pts, cols, rows):
    """True when the corner lattice carries on beyond a side of the detected grid (pattern given too small)."""
    board = _board(cols, rows)
    h, _ = cv2.findHomography(board, pts, 0)
    inner = np.median(_alternation(smooth, h, board))
    c, r = np.arange(cols, dtype=np.float64), np.arange(rows, dtype=np.float64)
    sides = [np.c_[c, np.full(cols, -1.0)], np.c_[c, np.full(cols, float(rows))],
             np.c_[np.full(rows, -1.0), r], np.c_[np.full(rows, float(cols)), r]]
    for side in sides:
        alt = _alternation(smooth, h, side)
        alt = alt[np.isfinite(alt)]
        # Past the last real corner row the quadrants see one square edge (half the alternation) at most.
        if alt.size and np.median(alt) > 0.75 * inner:
            return True
    return False


def find_corners(gray, pattern):
    """Sub-pixel inner chessboard corners (cols*rows, 2) in OpenCV order, or LirsError."""
    cols, rows = _parse_pattern(pattern)
    gray = np.asarray(gray)
    if gray.ndim != 2 or gray.dtype != np.uint8:
        raise LirsError("calibration needs an 8-bit gray image")
    corners = _detect(gray, (cols, rows))
    if corners is None:
        raise LirsError(f"no {cols}x{rows} chessboard found (pattern = inner corners per row x per column)")
    grid = corners.reshape(rows, cols, 2)
    spacing = min(np.linalg.norm(np.diff(grid, axis=0), axis=2).min(),
                  np.linalg.norm(np.diff(grid, axis=1), axis=2).min())
    half = int(np.clip(spacing / 4, 2, 25))   # the search window must stay inside the adjacent squares
    # A light blur removes the aliasing bias of sharp edges; it cannot move the centre of an X-corner, which is
    # point-symmetric. Measured on rendered boards it cuts the corner error from ~0.05 to ~0.005 px.
    smooth = cv2.GaussianBlur(gray.astype(np.float32), (0, 0), float(np.clip(spacing / 20, 0.5, 2.0)))
    criteria = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 200, 1e-5)
    corners = cv2.cornerSubPix(smooth, corners.astype(np.float32), (half, half), (-1, -1), criteria)
    pts = corners.reshape(-1, 2).astype(np.float64)
    if _grid_continues(smooth, pts, cols, rows):
        raise LirsError(f"the chessboard has more inner corners than {cols}x{rows}; give its full pattern size")
    return pts


def calibrate(gray, pattern=(9, 6)):
    """REMC matrix from an image of a chessboard lying on the work plane: (A, info).

    The homography maps the detected corners to an ideal square grid; the grid's similarity (scale, rotation,
    placement) is chosen so that A is the identity to first order at the image centre up to the perspective
    it removes: the centre stays put, its orientation and its area scale are kept. info holds the
    reprojection error of the corners in the corrected (pixel) frame.
    """
    cols, rows = _parse_pattern(pattern)
    img = find_corners(gray, (cols, rows))
    board = _board(cols, rows)
    centre = ((gray.shape[1] - 1) / 2.0, (gray.shape[0] - 1) / 2.0)
    g, _ = cv2.findHomography(img, board, 0)
    if g is None:
        raise LirsError("the chessboard corners do not determine a homography")
    b0, jac = homography_jacobian(g, *centre)
    if np.linalg.det(jac) < 0:               # corners came in mirrored order: flip the board's rows
        board[:, 1] = (rows - 1) - board[:, 1]
        g, _ = cv2.findHomography(img, board, 0)
        b0, jac = homography_jacobian(g, *centre)
    # Similarity S with S(b0) = centre and S * jac of unit determinant and no rotation (polar decomposition).
    u_, sv, vt = np.linalg.svd(jac)
    square_px = 1.0 / math.sqrt(sv[0] * sv[1])   # pixels per board square at the image centre
    lin = (u_ @ vt).T * square_px
    ideal = board @ lin.T + (np.asarray(centre) - lin @ b0)
    a, _ = cv2.findHomography(img, ideal, 0)
    a = check_matrix(a)
    err = np.hypot(*(np.stack(apply(a, img[:, 0], img[:, 1]), axis=1) - ideal).T)
    if err.max() > 0.1 * square_px:        # a mis-detected grid, far beyond any lens distortion
        raise LirsError(f"the detected {cols}x{rows} corners do not form a regular grid "
                        f"(worst corner {err.max():.1f} px off)")
    info = dict(pattern=[cols, rows], corners=int(len(img)), image_size=[int(gray.shape[1]), int(gray.shape[0])],
                square_px=float(square_px),
                rms_px=float(np.sqrt(np.mean(err ** 2))), max_px=float(err.max()))
    return a, info


def to_registers(a, width, height):
    """The core's REMC coefficient registers (SPEC 6.1) for the matrix a, or LirsError when a coefficient
    lies outside its register's range or the frame reaches w < 1/4 (the core's range)."""
    a = check_matrix(a)
    corners = [(0, 0), (width - 1, 0), (0, height - 1), (width - 1, height - 1)]
    w = min(a[2, 0] * u + a[2, 1] * v + 1.0 for u, v in corners)
    if w < 0.25:
        raise LirsError(f"the correction matrix reaches w = {w:.3g} < 1/4 inside the {width}x{height} frame, "
                        "beyond the core's REMC range")
    regs = {}
    for name, bits in fx.FRAC.items():
        c = float(a[int(name[1]) - 1, int(name[2]) - 1])
        v = round(c * 2.0 ** bits)
        if not -(1 << 31) <= v < (1 << 31):
            raise LirsError(f"correction coefficient a{name[1:]} = {c:.6g} lies outside the core's range "
                            f"(+-{2.0 ** (31 - bits):g})")
        regs["REMC_" + name] = v & 0xFFFFFFFF
    return regs


def from_registers(regs):
    """The matrix the core's REMC registers hold (the inverse of to_registers)."""
    a = np.eye(3)
    for name, bits in fx.FRAC.items():
        a[int(name[1]) - 1, int(name[2]) - 1] = fx.signed32(regs["REMC_" + name]) / 2.0 ** bits
    return a
