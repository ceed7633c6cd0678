# SPDX-License-Identifier: Apache-2.0
"""Geometric moments up to third order and the orientation quantities derived from them.

Pixel (x, y) = (column, row) at integer pixel centres, full-image coordinates. Binary masks give exact
integer moments (they equal cv2.moments(binaryImage=True)); gray weights give float moments. Points mapped by
REMC (eq. 26-27) use float coordinates and weights that include the Jacobian of the mapping.
"""

import math
from math import comb

import cv2
import numpy as np

from .angles import screen_angle, wrap180

ORDERS = [(p, order - p) for order in range(4) for p in range(order, -1, -1)]     # m00, m10, m01, m20, ...
NAMES = [f"m{p}{q}" for p, q in ORDERS]


def raw_moments(weights, x0=0, y0=0):
    """Raw moments m_pq (p + q <= 3) of a 2-D weight array whose pixel [0, 0] sits at image (x0, y0).

    Rows are first reduced to sums of x^p (one matrix product), then weighted by y^q. A boolean or integer
    array gives exact Python ints; a float array gives floats.
    """
    w = np.asarray(weights)
    exact = w.dtype == bool or np.issubdtype(w.dtype, np.integer)
    h, wd = w.shape
    # Local coordinates keep the sums small (exact in float64 for masks); shift to (x0, y0) afterwards.
    xp = np.vander(np.arange(wd, dtype=np.float64), 4, increasing=True)
    # (h, 4) row sums of x^p. cv2.gemm, not numpy's threaded BLAS, which stalls for milliseconds when the
    # cores are busy; integer sums stay exact in float64 (below 2^53).
    rows = cv2.gemm(w.astype(np.float64), xp, 1.0, None, 0.0)
    yq = np.vander(np.arange(h, dtype=np.float64), 4, increasing=True)
    if exact:
        rows = rows.astype(np.int64)
        yq = yq.astype(np.int64)
        local = {(p, q): int(yq[:, q] @ rows[:, p]) for p, q in ORDERS}
    else:
        local = {(p, q): dot(yq[:, q], rows[:, p]) for p, q in ORDERS}
    return shift({f"m{p}{q}": local[p, q] for p, q in ORDERS}, x0, y0)


def shift(m, dx, dy):
    """Raw moments of the same weights with every coordinate moved by (dx, dy) (binomial expansion)."""
    out = {}
    for p, q in ORDERS:
        out[f"m{p}{q}"] = sum(comb(p, i) * comb(q, j) * dx ** (p - i) * dy ** (q - j) * m[f"m{i}{j}"]
                              for i in range(p + 1) for j in range(q + 1))
    return out


def dot(a, b):
    """Dot product of 1-D arrays without BLAS, whose threaded ddot costs milliseconds on a busy machine."""
    return float(np.einsum("i,i->", a, b))


def raw_moments_points(x, y, w):
    """Raw moments (floats) of weighted points: coordinates x, y and weights w, 1-D arrays."""
    x = np.asarray(x, np.float64)
    y = np.asarray(y, np.float64)
    w = np.asarray(w, np.float64)
    xpow = [w, w * x, w * x * x, w * x * x * x]
    ypow = [None, y, y * y, y * y * y]
    return {f"m{p}{q}": float(xpow[p].sum()) if q == 0 else dot(xpow[p], ypow[q]) for p, q in ORDERS}


def centroid(m):
    return m["m10"] / m["m00"], m["m01"] / m["m00"]


def central_moments(m):
    """Central moments mu_pq (floats) from raw moments."""
    m00 = float(m["m00"])
    xc, yc = centroid(m)
    # float64 keeps ~13 significant digits of mu30 even for parts far from the origin of a large frame.
    mf = {k: float(v) for k, v in m.items()}
    mu = shift(mf, -xc, -yc)
    mu["m00"] = m00
    return {"mu" + k[1:]: v for k, v in mu.items()}


def axis_deg(mu):
    """Axis of least inertia as a screen angle in [0, 180): theta = 1/2 atan2(2 mu11, mu20 - mu02)."""
    theta_image = 0.5 * math.atan2(2.0 * mu["mu11"], mu["mu20"] - mu["mu02"])
    # Image y points down, so the screen angle is the negated image angle.
    return wrap180(-math.degrees(theta_image))


def anisotropy(mu):
    """|l1 - l2| / (l1 + l2) of the inertia tensor: 0 for isotropic inertia, 1 for a line."""
    tr = mu["mu20"] + mu["mu02"]
    if tr <= 0:
        return 0.0
    return math.hypot(mu["mu20"] - mu["mu02"], 2.0 * mu["mu11"]) / tr


def c21(mu):
    """Complex moment c21 = (mu30 + mu12) + i (mu21 + mu03) in image coordinates."""
    return complex(mu["mu30"] + mu["mu12"], mu["mu21"] + mu["mu03"])


def c21_deg(mu):
    """Screen direction of c21 in [0, 360); it rotates with the part (undefined for k-fold symmetry)."""
    c = c21(mu)
    return screen_angle(c.real, c.imag)
