# SPDX-License-Identifier: Apache-2.0
"""Image files in and out: every file becomes an 8-bit gray frame or a one-line LirsError.

Reading: colour is converted to gray. A 16-bit image is scaled to 8 bits by the bit depth of its data:
cameras store 10, 12 or 14-bit data in 16-bit files, so the depth is the smallest of 10, 12, 14 and 16
bits that holds the image's largest value, unless the caller states it (a larger value is then an
error); the value v becomes v >> (depth - 8). A float image is read as 0.0 black to 1.0 white. Files with
several pages or frames, and signed or 32-bit integer pixels, are refused.
"""

from pathlib import Path

import cv2
import numpy as np

from .errors import LirsError

DEPTHS = (10, 12, 14, 16)     # the depths of camera data that a 16-bit file may hold


def bit_depth(image, stated, path):
    """The depth a 16-bit image is scaled by."""
    top = int(image.max())
    if stated is None:
        return next(d for d in DEPTHS if top < 1 << d)
    if top >= 1 << stated:
        raise LirsError(f"image {path} holds the value {top}, beyond its {stated}-bit depth")
    return stated


def to_gray8(image, path, depth=None):
    """(8-bit gray frame, bit depth of the data: 8, 10..16, or 32 or 64 for float) of a decoded image."""
    if image.ndim == 3:
        if image.shape[2] not in (3, 4):
            raise LirsError(f"image {path} has {image.shape[2]} channels; lirs reads gray, BGR and BGRA images")
        image = cv2.cvtColor(image, cv2.COLOR_BGR2GRAY if image.shape[2] == 3 else cv2.COLOR_BGRA2GRAY)
    if image.dtype == np.uint8:
        return image, 8
    if image.dtype == np.uint16:
        depth = bit_depth(image, depth, path)
        return (image >> (depth - 8)).astype(np.uint8), depth
    if image.dtype in (np.float32, np.float64):
        lo, hi = float(image.min()), float(image.max())
        if not (0.0 <= lo and hi <= 1.0):       # also false for NaN
            raise LirsError(f"float image {path} holds values in [{lo:g}, {hi:g}]; lirs reads float images "
                            f"as 0.0 black to 1.0 white")
        return np.rint(image * 255.0).astype(np.uint8), 8 * image.itemsize
    raise LirsError(f"image {path} has {image.dtype} pixels; lirs reads 8 or 16-bit unsigned and float images")


def read_image(path, depth=None):
    """(8-bit gray frame, bit depth) of an image file; depth overrides the depth of 16-bit images."""
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise LirsError(f"cannot read image {path}: {exc.strerror or exc}") from None
    if not data:
        raise LirsError(f"image file {path} is empty")
    level = cv2.getLogLevel()
    cv2.setLogLevel(0)                   # a corrupt file is reported here, not by the decoder's warnings
    try:
        ok, pages = cv2.imdecodemulti(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    except cv2.error:
        ok = False
    finally:
        cv2.setLogLevel(level)
    if not ok or not pages or pages[0].size == 0:
        raise LirsError(f"cannot decode image {path} (corrupt or not an image)")
    if len(pages) > 1:
        raise LirsError(f"image {path} has {len(pages)} pages; lirs reads single-page images")
    return to_gray8(pages[0], path, depth)


def read_gray(path):
    """The 8-bit gray frame of an image file."""
    return read_image(path)[0]


def check_writable(path):
    """Refuse an output image path whose extension OpenCV cannot write, before any work is done."""
    if not cv2.haveImageWriter(str(path)):
        raise LirsError(f"cannot write image {path}: unknown image extension {Path(path).suffix!r} (use .png)")


def write_image(path, image):
    """Write an image file, creating its folder."""
    check_writable(path)
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        ok = cv2.imwrite(str(path), image)
    except (OSError, cv2.error):
        ok = False
    if not ok:
        raise LirsError(f"cannot write image {path}")
