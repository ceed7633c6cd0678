# SPDX-License-Identifier: Apache-2.0
"""The measured image with every part annotated, like the paper's Fig. 15 (`lirs measure --overlay`).

Per part: the bounding box (blue), the centroid (yellow), the separation line used (green), the direction
arrow (magenta) and a label with the part's number, rotation and status. A part that is no full answer
(lirs.measure.full_answer) gets a red, thicker box, a red tint and its flags in red, so that it stands out.
"""

import math

import cv2
import numpy as np

from .imagefile import write_image
from .measure import full_answer

# BGR
BOX = (255, 96, 0)
CENTROID = (0, 255, 255)
LINE = (0, 200, 0)
ARROW = (255, 0, 255)
UNTRUSTED = (0, 0, 255)
SHIFT = 4                    # drawing coordinates carry 4 fraction bits, so that the centroid is exact


def _pt(x, y):
    return round(x * (1 << SHIFT)), round(y * (1 << SHIFT))


def _along(cx, cy, deg, length):
    """Image point at `length` px from (cx, cy) in the screen direction deg (y points down)."""
    return cx + length * math.cos(math.radians(deg)), cy - length * math.sin(math.radians(deg))


def _label(obj, i, angle):
    return (f"#{i} {'-' if angle is None else f'{angle:.2f} deg'} "
            + ("ok" if full_answer(obj) else " ".join(obj["status"]) or "no answer"))


def draw(gray, objects, angles=None):
    """BGR image: the gray frame with every object annotated; the label gives angles[i], by default the
    object's rotation."""
    angles = [obj["rotation_deg"] for obj in objects] if angles is None else angles
    img = cv2.cvtColor(gray, cv2.COLOR_GRAY2BGR)
    h, w = gray.shape
    px = max(1, round(max(h, w) / 800))          # line width and font grow with the frame
    for i, obj in enumerate(objects):
        trusted = full_answer(obj)
        x0, y0, x1, y1 = obj["bbox"]
        if not trusted:
            roi = img[y0:y1 + 1, x0:x1 + 1]
            roi[:] = (0.7 * roi + 0.3 * np.array(UNTRUSTED)).astype(np.uint8)
        cv2.rectangle(img, (x0, y0), (x1, y1), BOX if trusted else UNTRUSTED, px if trusted else 3 * px)
        reach = 0.5 * max(x1 - x0, y1 - y0)
        if obj["centroid"] is not None:
            cx, cy = obj["centroid"]
            if obj["lirs"]["line_deg"] is not None:
                cv2.line(img, _pt(*_along(cx, cy, obj["lirs"]["line_deg"], -reach)),
                         _pt(*_along(cx, cy, obj["lirs"]["line_deg"], reach)), LINE, px, cv2.LINE_AA, SHIFT)
            if obj["direction_deg"] is not None:
                cv2.arrowedLine(img, _pt(cx, cy), _pt(*_along(cx, cy, obj["direction_deg"], 0.8 * reach)), ARROW,
                                2 * px, cv2.LINE_AA, SHIFT, tipLength=0.15)
            cv2.circle(img, _pt(cx, cy), 3 * px << SHIFT, CENTROID, -1, cv2.LINE_AA, SHIFT)
        text, scale = _label(obj, i, angles[i]), 0.5 * px
        (tw, th), base = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, scale, px)
        tx = min(x0, max(w - tw, 0))
        ty = y0 - base - 2 if y0 - base - 2 >= th else min(y1 + th + 2, h - base)     # above the box, else below
        cv2.putText(img, text, (tx, ty), cv2.FONT_HERSHEY_SIMPLEX, scale, BOX if trusted else UNTRUSTED, px,
                    cv2.LINE_AA)
    return img


def write(path, gray, objects, angles=None):
    write_image(path, draw(gray, objects, angles))
