# SPDX-License-Identifier: Apache-2.0
"""Float (double precision) LIRS measurement: the accuracy yardstick for the fixed-point core.

Per part (paper section 3.2): moments -> axis theta (eq. 5) -> centrosymmetry judgment by 180-degree
self-overlap (3.2.1) -> separation lines through the centroid at theta + n*alpha until the two sides differ in
area (3.2.2) -> direction vector from the centroid to the smaller side's centroid -> rotation angle (3.2.3).
"binary" mode weighs mask pixels by 1; "subpixel" mode weighs pixels by their gray level and splits the pixels
a separation line cuts by the exact area of the pixel square on each side.

The trust rule (README, SPEC 6.3): an object is a full 360-degree answer only when it has a rotation and
no status flag at all. Against a reference part, a part whose area or rotation-invariant shape signature
differs beyond MATCH_TOL is flagged mismatch; the signature comes from the moments and the LIRS split
areas, fields that every engine reports.
"""

import cmath
import math

import cv2
import numpy as np

from . import moments as mom
from . import remc as remc_mod
from .angles import screen_angle, wrap180, wrap360
from .errors import LirsError
from .preprocess import PreprocessConfig, find_parts

MODES = ("binary", "subpixel")
# Largest signature differences from the reference part (signature_distance). Every part of the shape
# library matches its own reference within them at any rotation, with noise 4 and blur 0.8 and through
# cameras tilted by (8, 8) and (12, -6) degrees; touching parts, a part missing a tenth of its area and
# another part do not (README, "The trust rule").
MATCH_TOL = {"area": 0.10, "second": 0.12, "third": 0.08, "split": 0.03}
PAD = 4                  # roi margin around a part, for the background level and the sub-pixel edge ring
_DISK3 = np.ones((3, 3), np.uint8)
_DISK5 = np.ones((5, 5), np.uint8)


def gray_levels(part, polarity):
    """(background, part) gray levels of one part: medians away from its edges (robust to noise and blur)."""
    g = part.gray
    inner = cv2.erode(part.mask.view(np.uint8), _DISK5).view(bool)
    if not inner.any():
        inner = part.mask
    outside = ~cv2.dilate(part.mask.view(np.uint8), _DISK5).view(bool) & ~part.binary
    hi = float(np.median(g[inner]))
    if outside.any():
        lo = float(np.median(g[outside]))
    else:                # no background visible in the roi: take the extreme level
        lo = 255.0 if polarity == "dark" else 0.0
    return lo, hi


def check_levels(levels):
    """(background, part) gray levels given for the sub-pixel weights: two different levels in 0..255."""
    lo, hi = levels
    if not (0.0 <= lo <= 255.0 and 0.0 <= hi <= 255.0) or lo == hi:      # also false for NaN
        raise LirsError(f"the sub-pixel levels must be two different gray levels in 0..255, not {lo:g},{hi:g}")


def mass(part, cfg, mode, levels):
    """Weight of every roi pixel: the mask (binary) or the clamped gray ramp over the part's edge ring."""
    if mode == "binary":
        return part.mask
    lo, hi = levels if levels is not None else gray_levels(part, cfg.polarity)
    if hi == lo:
        raise LirsError("sub-pixel mode needs different background and part gray levels")
    # Partly covered pixels lie within one pixel of the mask (any part pixel there is the same component).
    ring = cv2.dilate(part.mask.view(np.uint8), _DISK3).view(bool)
    w = (part.gray.astype(np.float64) - lo) * (1.0 / (hi - lo))
    np.clip(w, 0.0, 1.0, out=w)
    w[~ring] = 0.0
    return w


def self_overlap(w, cx, cy):
    """sum(min(w, w rotated by 180 degrees about (cx, cy))) / sum(w), roi coordinates."""
    wf = w.astype(np.float32)
    rot = cv2.warpAffine(wf, np.float32([[-1, 0, 2 * cx], [0, -1, 2 * cy]]), (wf.shape[1], wf.shape[0]),
                         flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0)
    return float(np.minimum(wf, rot).sum() / wf.sum())


def square_fraction(s, a, b):
    """Area of the unit pixel square on the positive side of a line.

    s: signed distance of the pixel centre from the line; a, b: absolute components of the line's unit
    normal in the pixel's own axes. The projection of the square on the normal is the sum of two uniform
    variables of widths a and b, so the fraction is the trapezoid's cumulative distribution.
    """
    a, b = np.maximum(a, b), np.minimum(a, b)
    t = np.clip(s + 0.5 * (a + b), 0.0, a + b)
    bs = np.maximum(b, 1e-12)
    return np.where(t < b, t * t / (2 * a * bs),
                    np.where(t <= a, (t - 0.5 * b) / a, 1.0 - (a + b - t) ** 2 / (2 * a * bs)))


class Points:
    """The part as weighted points in the measurement plane (pixels, or REMC-corrected coordinates)."""

    def __init__(self, w, origin, remc):
        nz = cv2.findNonZero((w > 0).view(np.uint8))
        xs, ys = (nz[:, 0, 0], nz[:, 0, 1]) if nz is not None else (np.zeros(0, int), np.zeros(0, int))
        self.w = np.ones(len(xs)) if w.dtype == bool else w[ys, xs]
        self.x = xs + float(origin[0])
        self.y = ys + float(origin[1])
        self.jac = None
        if remc is not None:
            a = remc
            u, v = self.x, self.y
            self.x, self.y = remc_mod.apply(a, u, v)
            self.w = self.w * np.abs(remc_mod.jacobian(a, u, v))
            # Per-pixel 2x2 Jacobian d(u', v') / d(u, v) of eq. 26-27, for the sub-pixel line cut.
            w = a[2, 0] * u + a[2, 1] * v + a[2, 2]
            self.jac = [[(a[0, 0] - self.x * a[2, 0]) / w, (a[0, 1] - self.x * a[2, 1]) / w],
                        [(a[1, 0] - self.y * a[2, 0]) / w, (a[1, 1] - self.y * a[2, 1]) / w]]

    def side_weights(self, cx, cy, phi_deg, fractional):
        """Weight of each point on side D1 of the line through (cx, cy) with screen angle phi.

        D1 holds the points with d_x (y - cy) - d_y (x - cx) > 0, d = (cos phi, -sin phi) the line's
        image-space direction; points on the line go to D2 (eq. 9).
        """
        dx, dy = math.cos(math.radians(phi_deg)), -math.sin(math.radians(phi_deg))
        nx, ny = -dy, dx
        s = nx * (self.x - cx) + ny * (self.y - cy)
        if not fractional:
            return self.w * (s > 0)
        if self.jac is None:
            a, b, scale = abs(nx), abs(ny), 1.0
        else:
            # A mapped pixel is the parallelogram J * square: pull the normal back into pixel axes.
            (j00, j01), (j10, j11) = self.jac
            lx, ly = nx * j00 + ny * j10, nx * j01 + ny * j11
            scale = np.hypot(lx, ly)
            a, b = np.abs(lx) / scale, np.abs(ly) / scale
        frac = (s > 0).astype(np.float64)
        d = s / scale
        band = np.abs(d) < 0.7072          # farther pixel centres lie wholly on one side
        if np.ndim(a):
            a, b = a[band], b[band]
        frac[band] = square_fraction(d[band], a, b)
        return self.w * frac


def lirs_split(pts, cx, cy, area, axis, cfg, fractional):
    """Try the separation lines theta + n*alpha; return (n, line_deg, A1, A2, smaller side's centroid or None)."""
    for n in range(1, cfg.iter_limit + 1):
        phi = wrap180(axis + n * cfg.alpha_deg)
        w1 = pts.side_weights(cx, cy, phi, fractional)
        a1 = float(w1.sum())
        a2 = area - a1
        if abs(a1 - a2) > cfg.eq_thr * area:
            if a1 < a2:
                small = (mom.dot(w1, pts.x) / a1, mom.dot(w1, pts.y) / a1)
            else:
                w2 = pts.w - w1
                small = (mom.dot(w2, pts.x) / a2, mom.dot(w2, pts.y) / a2)
            return n, phi, a1, a2, small
    return cfg.iter_limit, phi, a1, a2, None


def measure_part(part, cfg, mode="binary", remc=None, levels=None, ref_deg=None):
    """Measure one Part (lirs.preprocess); returns the object dict of measure_image."""
    # reduced exactly first: direction - 1e20 would lose the direction
    ref_deg = math.fmod(cfg.ref_angle_deg if ref_deg is None else ref_deg, 360.0)
    w = mass(part, cfg, mode, levels)
    pts = Points(w, part.origin, remc)
    m = (mom.raw_moments(w, *part.origin) if remc is None
         else mom.raw_moments_points(pts.x, pts.y, pts.w))
    status = ["border"] if part.border else []
    obj = {"bbox": list(part.bbox), "area": m["m00"], "moments": m, "centroid": None, "axis_deg": None,
           "direction_deg": None, "rotation_deg": None, "c21_deg": None, "status": status,
           "lirs": {"n": 0, "line_deg": None, "areas": None, "vector": None, "overlap": None,
                    "anisotropy": None}}
    if int(part.mask.sum()) < cfg.min_area:
        status.append("too_small")
        return obj
    if not m["m00"] > 0:         # sub-pixel levels that give every pixel of the part zero weight
        status.append("empty")
        return obj
    cx, cy = mom.centroid(m)
    mu = mom.central_moments(m)
    axis = mom.axis_deg(mu)
    aniso = mom.anisotropy(mu)
    # The symmetry judgment happens in the image itself, about the image-space centroid (roi coordinates).
    if remc is None:
        overlap = self_overlap(w, cx - part.origin[0], cy - part.origin[1])
    else:
        overlap = self_overlap(w, *mom.centroid(mom.raw_moments(w)))
    obj.update(centroid=[cx, cy], axis_deg=axis, c21_deg=mom.c21_deg(mu))
    obj["lirs"].update(overlap=overlap, anisotropy=aniso)
    isotropic = aniso <= cfg.iso_thr
    if isotropic:
        status.append("isotropic")
        obj["axis_deg"] = None
    if overlap >= cfg.cs_thr:
        status.append("centrosymmetric")
        if not isotropic:        # the axis is the whole answer, modulo 180 degrees
            obj["direction_deg"] = axis
            obj["rotation_deg"] = wrap180(axis - ref_deg)
        return obj
    if isotropic:                # theta is arbitrary, so any separation line would be too
        return obj
    n, phi, a1, a2, small = lirs_split(pts, cx, cy, float(m["m00"]), axis, cfg, mode == "subpixel")
    obj["lirs"].update(n=n, line_deg=phi, areas=sorted([a1, a2]))
    if small is None:
        status.append("no_split")
        return obj
    obj["lirs"]["vector"] = [small[0] - cx, small[1] - cy]
    direction = screen_angle(small[0] - cx, small[1] - cy)
    obj["direction_deg"] = direction
    obj["rotation_deg"] = wrap360(direction - ref_deg)
    return obj


def full_answer(obj):
    """The trust rule: a full 360-degree answer has a rotation and no flag (border, mismatch, ...) at all."""
    return obj["rotation_deg"] is not None and not obj["status"]


def reference_object(objects):
    """The part of a reference image that defines rotation 0 and the reference shape: its largest whole
    part with a direction (a part cut by the border or flagged otherwise is no reference)."""
    objs = [o for o in objects if o["direction_deg"] is not None and set(o["status"]) <= {"centrosymmetric"}]
    if not objs:
        raise LirsError("the reference image has no whole part with a measurable direction")
    return max(objs, key=lambda o: o["area"])


def signature(obj):
    """Rotation-invariant shape quantities of an object, from its raw moments and LIRS split areas.

    spread (mu20 + mu02) / A^2 and anisotropy |(mu20 - mu02) + 2i mu11| / A^2 are the second-order
    invariants; c21 and c30, the third-order complex moments in screen coordinates divided by A^2.5, are
    compared by magnitude. Where both parts have a full 360-degree direction, c21 is compared by its angle
    to the direction too, which tells a part from its mirror image and a direction turned by 180 degrees,
    and so is the split (without a direction, the separation line is arbitrary).
    """
    mu = mom.central_moments(obj["moments"])
    a = mu["mu00"]
    direction = None if "centrosymmetric" in obj["status"] else obj["direction_deg"]
    areas = obj["lirs"]["areas"] if direction is not None else None
    return {"area": a, "spread": (mu["mu20"] + mu["mu02"]) / a ** 2,
            "anisotropy": math.hypot(mu["mu20"] - mu["mu02"], 2 * mu["mu11"]) / a ** 2,
            # screen y points up: the screen moments are the conjugates of the image ones
            "c21": complex(mu["mu30"] + mu["mu12"], -(mu["mu21"] + mu["mu03"])) / a ** 2.5,
            "c30": complex(mu["mu30"] - 3 * mu["mu12"], mu["mu03"] - 3 * mu["mu21"]) / a ** 2.5,
            "direction": direction, "split": areas[0] / a if areas else None}


def signature_distance(s, r):
    """Differences of signature s from the reference signature r, each to be compared with MATCH_TOL:
    relative area; second-order invariants over r's spread, third-order ones over its spread^1.5 (the
    scale of each order); the smaller LIRS side's share of the area."""
    if s["direction"] is None or r["direction"] is None:
        c21, c21_ref = abs(s["c21"]), abs(r["c21"])
    else:
        c21 = s["c21"] * cmath.exp(-1j * math.radians(s["direction"]))
        c21_ref = r["c21"] * cmath.exp(-1j * math.radians(r["direction"]))
    return {"area": abs(s["area"] / r["area"] - 1.0),
            "second": max(abs(s["spread"] - r["spread"]), abs(s["anisotropy"] - r["anisotropy"])) / r["spread"],
            "third": max(abs(c21 - c21_ref), abs(abs(s["c30"]) - abs(r["c30"]))) / r["spread"] ** 1.5,
            "split": 0.0 if s["split"] is None or r["split"] is None else abs(s["split"] - r["split"])}


def flag_mismatch(objects, ref):
    """Add mismatch to every object whose signature differs from the reference object's beyond MATCH_TOL."""
    r = signature(ref)
    for obj in objects:
        if obj["area"] > 0:
            d = signature_distance(signature(obj), r)
            if any(d[k] > MATCH_TOL[k] for k in MATCH_TOL):
                obj["status"].append("mismatch")
    return objects


def measure_image(gray, cfg, mode="binary", remc=None, pre=PreprocessConfig(), reference=None, levels=None):
    """Measure every part of a gray frame; [] when there is none.

    reference: None (use cfg.ref_angle_deg) or a gray image whose largest whole part defines rotation 0
    and the shape every part is checked against (flag mismatch).
    levels: (background, part) gray levels for sub-pixel weights; None estimates them per part.
    """
    if mode not in MODES:
        raise LirsError(f"mode must be one of {', '.join(MODES)}, not {mode!r}")
    if levels is not None:
        check_levels(levels)
    ref = None if reference is None else reference_object(measure_image(reference, cfg, mode, remc, pre,
                                                                        levels=levels))
    parts = find_parts(gray, cfg, pre, pad=PAD if mode == "subpixel" else 0)
    objects = [measure_part(p, cfg, mode, remc, levels, None if ref is None else ref["direction_deg"]) for p in parts]
    return objects if ref is None else flag_mismatch(objects, ref)
