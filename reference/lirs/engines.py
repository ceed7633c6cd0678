# SPDX-License-Identifier: Apache-2.0
"""The core engines behind `--engine fixed|rtl|hls`: the same frames, the same records.

The image goes to the core once, as one frame: software only preprocesses it as the float reference does
(denoise, the threshold, morphology), the core finds the parts and sends a record per part, which becomes
the float reference's object schema. With `roi`, software finds the parts instead (lirs.preprocess) and
sends each part's region of interest as a frame of its own, as the paper does: for images larger than the
core's frame or with more parts than MAX_PARTS. Settings the core cannot carry out are refused
(check_core), never answered differently from the float engine.
"""

import importlib
import math

import numpy as np

from . import remc as remc_mod
from .config import LirsConfig
from .errors import LirsError
from .fixed.cases import frame_events
from .fixed.core import Core
from .fixed.layout import FLAGS
from .fixed.params import ANGLE_W, CENT_FRAC, Params
from .fixed.post import unpack
from .moments import NAMES, shift
from .preprocess import PreprocessConfig, binarise, denoised, find_parts, morphology

ENGINES = ("fixed", "rtl", "hls")
# pad ROIs by one pixel so that the core's border flag means "touches the image border"
ROI_PAD = 1
HALF_TURN = 1 << (ANGLE_W - 1)


def check_core(cfg, params):
    """Refuse the settings the core would clamp or round away (SPEC.md 6.1); LirsConfig checked the rest."""
    if cfg.iter_limit > params.N_LINES:
        raise LirsError(f"iter_limit {cfg.iter_limit} is more than the core's N_LINES = {params.N_LINES} "
                        f"separation lines; use --engine float or a core built with N_LINES >= {cfg.iter_limit}")
    if registers(cfg)["ALPHA"] % HALF_TURN == 0:
        raise LirsError(f"alpha_deg {cfg.alpha_deg:g} rounds to a multiple of 180 degrees in the core's "
                        f"{ANGLE_W}-bit ALPHA register")


def registers(cfg, threshold=None):
    """Core register values for a LirsConfig (thresholds as 2^16 fractions, angles as 2^24 binary angles)."""
    turn = 1 << ANGLE_W
    t = cfg.threshold if threshold is None else threshold
    return {
        "CTRL": int(cfg.polarity == "dark"),
        "THRESHOLD": t,
        "ALPHA": round(cfg.alpha_deg / 360.0 * turn) % turn,
        "ITER_LIMIT": cfg.iter_limit,
        "EQ_THR": round(cfg.eq_thr * 65536),
        "CS_THR": round(cfg.cs_thr * 65536),
        "ISO_THR": round(cfg.iso_thr * 65536),
        "MIN_AREA": cfg.min_area,
        # fmod is exact: a large angle neither overflows nor loses its fraction
        "REF_ANGLE": round(math.fmod(cfg.ref_angle_deg, 360.0) / 360.0 * turn) % turn,
    }


def polarity_threshold(t, dark):
    """THRESHOLD for the float reference's threshold t: it takes g <= t as a dark part, the core g < THRESHOLD."""
    if dark and t > 254:
        raise LirsError("a dark-part threshold of 255 cannot be expressed in the core's THRESHOLD register")
    return t + 1 if dark else t


def core_frame(gray, cfg, pre):
    """The frame and the THRESHOLD and CTRL values whose part pixels are the float reference's: the
    (denoised) image, or after morphology the mask itself (255 part, 0 background); None when the float
    reference finds no threshold (Otsu on a constant image)."""
    if pre.threshold == "otsu" and gray.min() == gray.max():
        return None
    img = denoised(gray, pre)
    b, t = binarise(img, cfg, pre)
    if pre.open_px or pre.close_px:
        return np.where(morphology(b, pre) > 0, 255, 0).astype(np.uint8), 128, 0
    dark = cfg.polarity == "dark"
    return img, polarity_threshold(t, dark), int(dark)


def roi_frame(part, cfg, pre):
    """The frame the core sees for one part and the threshold register that reproduces the part's mask.

    Pixels of other components become background. After morphology the mask no longer follows from the
    gray levels, so the mask itself is sent (255 part, 0 background, threshold 128).
    """
    if pre.open_px or pre.close_px:
        return np.where(part.mask, 255, 0).astype(np.uint8), 128, "bright"
    dark = cfg.polarity == "dark"
    thr = polarity_threshold(part.threshold, dark)
    return np.where(part.mask, part.gray, 255 if dark else 0).astype(np.uint8), thr, cfg.polarity


# flags after which the record's direction is no answer (the float reference's null rule); an isotropic
# part's axis, hence its separation line, is arbitrary
NO_DIRECTION = {"empty", "too_small", "no_split", "table_full", "isotropic"}


def record_object(f, origin, alpha, corrected=False):
    """The float reference's object schema from a record's fields (ROI at origin; ALPHA register alpha).

    Undefined quantities are None, as in the float reference: the axis of an isotropic part and the
    direction of any part flagged NO_DIRECTION. With REMC (corrected) the centroid is in the corrected
    frame already; bounding box and moments stay the pixels' (SPEC 4.10).
    """
    ox, oy = origin
    cx, cy = (0, 0) if corrected else origin
    deg = 360.0 / (1 << ANGLE_W)
    n = f["m00"]
    status = [name for name, bit in FLAGS.items() if f["flags"] >> bit & 1]
    flags = set(status)
    iso = "isotropic" in flags
    defined = not flags & NO_DIRECTION
    return {
        "bbox": [f["xmin"] + ox, f["ymin"] + oy, f["xmax"] + ox, f["ymax"] + oy],
        "area": n,
        "moments": shift({k: f[k] for k in NAMES}, ox, oy),
        "centroid": [f["xc"] / (1 << CENT_FRAC) + cx, f["yc"] / (1 << CENT_FRAC) + cy] if n else None,
        "axis_deg": None if iso or not n else f["axis"] * deg,
        "direction_deg": f["direction"] * deg if defined else None,
        "rotation_deg": f["rotation"] * deg if defined else None,
        "c21_deg": f["c21"] * deg if n else None,
        "status": status,
        "lirs": {"n": f["n_used"], "areas": [f["area_small"], f["area_large"]] if f["n_used"] else None,
                 "line_deg": (f["axis"] + f["n_used"] * alpha) % HALF_TURN * deg if f["n_used"] else None,
                 "vector": None, "overlap": f["overlap"] / n if n else None},
        "record": f,
    }


def run_events(engine, events, params):
    """Record words of every frame in events from the named engine, and per record a dict of the
    engine's extra numbers (the RTL harness reports the post-frame latency in cycles)."""
    if engine == "fixed":
        core, out = Core(params), []
        for ev in events:
            if ev[0] == "write":
                core.write(ev[1], ev[2])
            elif ev[0] == "reset":
                core.reset()
            else:
                out += [r.words for r in core.feed(*ev[1:])]
        return out, [{} for _ in out]
    if engine in ("rtl", "hls"):
        return importlib.import_module(f".engine_{engine}", __package__).run_events(events, params)
    raise LirsError(f"unknown engine {engine!r} (choose from float, {', '.join(ENGINES)})")


def _trimmed(n, before, length, limit):
    """Slice of a ROI axis of n pixels (part of `length` after `before` margin pixels) no longer than limit."""
    excess = max(n - limit, 0)
    after = min(excess, n - before - length)         # trim the margin after the part first
    return slice(excess - after, n - after)


def fit_roi(part, params):
    """(rows, cols) slices of the part's padded ROI that fit the core's MAX_W x MAX_H frame.

    The padding stays only where the frame has room for it, so a part of up to MAX_W x MAX_H pixels is
    measured; without padding on a side, the core flags border for a part that may not touch the image's.
    """
    x0, y0, x1, y1 = part.bbox
    w, h = x1 - x0 + 1, y1 - y0 + 1
    if w > params.MAX_W or h > params.MAX_H:
        raise LirsError(f"part at ({x0}, {y0}) is {w}x{h} px, larger than the core's "
                        f"MAX_W x MAX_H = {params.MAX_W}x{params.MAX_H}")
    return (_trimmed(part.mask.shape[0], y0 - part.origin[1], h, params.MAX_H),
            _trimmed(part.mask.shape[1], x0 - part.origin[0], w, params.MAX_W))


def core_params(engine, params, remc):
    """The core the engine simulates: the default build, or with a matrix the REMC build (the model's,
    hls/ with LIRS_REMC=1, rtl/ with REMC=1)."""
    if remc is None:
        return params or Params()
    if params and not params.REMC:
        raise LirsError(f"the {engine} core with these parameters is built without REMC (CAPACITY bit 8 is 0); "
                        "build it with REMC = 1 to measure with --remc")
    return params or Params(REMC=1)


def remc_registers(remc, origin, width, height):
    """The REMC registers of a frame whose pixel (0, 0) is the image's pixel origin; {} without REMC."""
    if remc is None:
        return {}
    ox, oy = origin
    return remc_mod.to_registers(remc @ np.array([[1.0, 0, ox], [0, 1.0, oy], [0, 0, 1.0]]), width, height)


def measure_parts(parts, cfg, engine, pre, params=None, remc=None):
    """One object per part, measured by the engine: each part's ROI is one frame."""
    params = core_params(engine, params, remc)
    check_core(cfg, params)
    events, origins = [], []
    for part in parts:
        img, thr, polarity = roi_frame(part, cfg, pre)
        rows, cols = fit_roi(part, params)
        origin = (part.origin[0] + cols.start, part.origin[1] + rows.start)
        roi = img[rows, cols]
        regs = dict(registers(cfg, thr), CTRL=int(polarity == "dark"), MIN_BLOB=1,   # the part, whatever its size
                    **remc_registers(remc, origin, roi.shape[1], roi.shape[0]))
        events += frame_events(roi, regs)
        origins.append(origin)
    words, extras = run_events(engine, events, params) if events else ([], [])
    if len(words) != len(parts):
        raise LirsError(f"engine {engine} returned {len(words)} records for {len(parts)} parts")
    alpha = registers(cfg)["ALPHA"]
    objects = [record_object(unpack(w), o, alpha, remc is not None) for w, o in zip(words, origins)]
    for obj, extra, part in zip(objects, extras, parts):
        obj["core"] = extra
        if "border" in obj["status"] and not part.border:    # the edge of a ROI trimmed by fit_roi
            obj["status"].remove("border")
    return objects


def measure_image(gray, cfg=None, engine="fixed", pre=None, roi=False, params=None, remc=None):
    """Objects of every part in a gray image, rotation against cfg.ref_angle_deg, ordered as the float
    reference orders its parts (top to bottom, left to right); with roi, one frame per part; remc: the
    float 3x3 correction matrix (lirs.remc), into the core's registers."""
    cfg = cfg or LirsConfig()
    pre = pre or PreprocessConfig()
    params = core_params(engine, params, remc)
    if roi:
        return measure_parts(find_parts(gray, cfg, pre, pad=ROI_PAD), cfg, engine, pre, params, remc)
    check_core(cfg, params)
    h, w = gray.shape
    if w > params.MAX_W or h > params.MAX_H:
        raise LirsError(f"the image is {w}x{h} px, larger than the core's MAX_W x MAX_H = "
                        f"{params.MAX_W}x{params.MAX_H}; measure it part by part (--roi)")
    if pre.min_blob > (1 << 16) - 1:
        raise LirsError(f"min_blob {pre.min_blob} is more than the core's 16-bit MIN_BLOB register holds")
    frame = core_frame(gray, cfg, pre)
    if frame is None:
        return []
    img, thr, ctrl = frame
    regs = dict(registers(cfg, thr), CTRL=ctrl, MIN_BLOB=pre.min_blob, **remc_registers(remc, (0, 0), w, h))
    words, extras = run_events(engine, frame_events(img, regs), params)
    records = [unpack(wd) for wd in words]
    if not records or len(records) != max(records[0]["parts"], 1):
        raise LirsError(f"engine {engine} returned {len(records)} records for one frame")
    if records[0]["parts_dropped"]:
        raise LirsError(f"the image holds {records[0]['parts'] + records[0]['parts_dropped']} parts, more than "
                        f"the core's MAX_PARTS = {params.MAX_PARTS}; measure it part by part (--roi)")
    alpha = registers(cfg)["ALPHA"]
    objects = []
    for f, extra in zip(records, extras):
        if f["parts"]:
            objects.append(dict(record_object(f, (0, 0), alpha, remc is not None), core=extra))
    return sorted(objects, key=lambda o: (o["bbox"][1], o["bbox"][0]))
