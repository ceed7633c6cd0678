# SPDX-License-Identifier: Apache-2.0
"""Image preprocessing (paper section 3.1): denoise, binarise, clean up and split the frame into parts."""

from dataclasses import dataclass

import cv2
import numpy as np

from .config import RANGES, Range, check_fields
from .errors import LirsError

# Opening or closing with a larger radius takes seconds per frame.
MAX_RADIUS_PX = 64
_RADIUS = Range(True, 0, MAX_RADIUS_PX, limit="a larger radius removes parts, not specks")
_RANGES = {"open_px": _RADIUS, "close_px": _RADIUS,
           "min_blob": Range(True, 1, 2 ** 31 - 1)}


@dataclass(frozen=True)
class PreprocessConfig:
    denoise: str = "none"        # "none" | "median" | "gaussian" (3x3) before thresholding
    threshold: object = None     # None: LirsConfig.threshold; an int 0..255; or "otsu"
    open_px: int = 0             # radius of a morphological opening (removes specks), 0 = off
    close_px: int = 0            # radius of a morphological closing (fills cracks), 0 = off
    min_blob: int = 16           # smaller connected components are ignored as dirt

    def __post_init__(self):
        if self.denoise not in ("none", "median", "gaussian"):
            raise LirsError(f"denoise must be none, median or gaussian, not {self.denoise!r}")
        if self.threshold not in (None, "otsu"):
            RANGES["threshold"].check("threshold", self.threshold)
        check_fields(self, _RANGES)


@dataclass
class Part:
    label: int           # 1.. in the order find_parts returns the parts
    bbox: tuple          # (x0, y0, x1, y1) of the component, inclusive, image pixels
    origin: tuple        # image (x, y) of roi pixel [0, 0]: the bbox grown by `pad`, clipped to the image
    mask: np.ndarray     # bool, this component, roi
    gray: np.ndarray     # uint8, the (denoised) image, roi
    binary: np.ndarray   # bool, every part pixel of the thresholded frame, roi
    threshold: int       # effective threshold in the polarity's sense
    border: bool         # the component touches the image border


def denoised(gray, pre):
    if pre.denoise == "median":
        return cv2.medianBlur(gray, 3)
    if pre.denoise == "gaussian":
        return cv2.GaussianBlur(gray, (3, 3), 0)
    return gray


def binarise(gray, cfg, pre):
    """Binary part mask (uint8 0/1) and the threshold t: part pixel g >= t ("bright") or g <= t ("dark")."""
    dark = cfg.polarity == "dark"
    if pre.threshold == "otsu":
        t_otsu, _ = cv2.threshold(gray, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
        t = int(t_otsu) if dark else int(t_otsu) + 1
    else:
        t = cfg.threshold if pre.threshold is None else pre.threshold
    if dark:
        _, b = cv2.threshold(gray, t, 1, cv2.THRESH_BINARY_INV)
    else:
        _, b = cv2.threshold(gray, t - 1, 1, cv2.THRESH_BINARY)
    return b, t


def morphology(b, pre):
    for radius, op in ((pre.open_px, cv2.MORPH_OPEN), (pre.close_px, cv2.MORPH_CLOSE)):
        if radius:
            k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * radius + 1, 2 * radius + 1))
            b = cv2.morphologyEx(b, op, k)
    return b


def check_gray(gray):
    if not isinstance(gray, np.ndarray) or gray.ndim != 2 or gray.dtype != np.uint8 or gray.size == 0:
        raise LirsError("expected a non-empty 8-bit gray image")


def merged_boxes(b, min_blob):
    """Disjoint boxes (x0, y0, x1, y1), exclusive ends, each holding whole 8-connected components of b.

    Outer contours are cheap to trace on a full frame; components nested in holes lie inside their
    container's box, and boxes that overlap are merged until none does.
    """
    contours, _ = cv2.findContours(b, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    boxes = []
    for c in contours:
        x, y, bw, bh = cv2.boundingRect(c)
        if bw * bh >= min_blob:          # a smaller box cannot hold min_blob pixels
            boxes.append([x, y, x + bw, y + bh])
    merged = True
    while merged:
        merged = False
        out = []
        for bx in boxes:
            for ob in out:
                if bx[0] < ob[2] and ob[0] < bx[2] and bx[1] < ob[3] and ob[1] < bx[3]:
                    ob[:] = [min(bx[0], ob[0]), min(bx[1], ob[1]), max(bx[2], ob[2]), max(bx[3], ob[3])]
                    merged = True
                    break
            else:
                out.append(bx)
        boxes = out
    return boxes


def find_parts(gray, cfg, pre=PreprocessConfig(), pad=0):
    """One Part per 8-connected component of at least pre.min_blob pixels, top to bottom, left to right.

    `pad` grows each roi beyond the component's bbox (clipped to the image). A frame with no part pixel
    gives [] (the caller reports it); a frame that is all part gives one part, flagged border. Otsu finds
    no threshold in a constant frame, which gives [] too.
    """
    check_gray(gray)
    lo, hi, _, _ = cv2.minMaxLoc(gray)
    if lo == hi and pre.threshold == "otsu":
        return []
    img = denoised(gray, pre)
    b, t = binarise(img, cfg, pre)
    b = morphology(b, pre)
    h, w = gray.shape
    binary = b.view(bool)
    parts = []
    # Labelling box by box instead of the whole frame is several times faster for sparse frames.
    for bx0, by0, bx1, by1 in merged_boxes(b, pre.min_blob):
        n, labels, stats, _ = cv2.connectedComponentsWithStats(b[by0:by1, bx0:bx1], connectivity=8,
                                                               ltype=cv2.CV_32S)
        for k in range(1, n):
            x, y, bw, bh, area = (int(v) for v in stats[k])
            if area < pre.min_blob:
                continue
            x, y = x + bx0, y + by0
            x1, y1 = x + bw - 1, y + bh - 1
            ox, oy = max(x - pad, 0), max(y - pad, 0)
            ex, ey = min(x1 + pad, w - 1) + 1, min(y1 + pad, h - 1) + 1
            mask = np.zeros((ey - oy, ex - ox), bool)
            # The component's own bbox lies inside its labelling box; the padding may reach beyond it.
            mask[y - oy:y1 + 1 - oy, x - ox:x1 + 1 - ox] = labels[y - by0:y1 + 1 - by0, x - bx0:x1 + 1 - bx0] == k
            parts.append(Part(label=0, bbox=(x, y, x1, y1), origin=(ox, oy), mask=mask, gray=img[oy:ey, ox:ex],
                              binary=binary[oy:ey, ox:ex], threshold=t,
                              border=x == 0 or y == 0 or x1 == w - 1 or y1 == h - 1))
    parts.sort(key=lambda p: (p.bbox[1], p.bbox[0]))
    for i, p in enumerate(parts):
        p.label = i + 1
    return parts
