# SPDX-License-Identifier: Apache-2.0
"""Stimulus for the golden model, the vector files and the hardware benches: events in stream order.

An event is ("write", REG, value), ("reset",) or ("beats", tdata, tuser, tlast) (see vectors.py).
"""

import numpy as np

import cv2

from .core import frame_beats
from .params import Params

SHAPED_SIZES = ((48, 40), (96, 80), (160, 160))


def frame_events(image, regs=None):
    """Register writes (FRAME_H = image height unless given) followed by the frame's beats."""
    regs = dict(regs or {})
    regs.setdefault("FRAME_H", image.shape[0])
    return [("write", k, v) for k, v in regs.items()] + [("beats",) + frame_beats(image)]


def random_regs(rng, params):
    """A random but valid configuration (thresholds as fractions of 2^16)."""
    return {
        "ALPHA": int(rng.integers(0, 1 << 24)),
        "ITER_LIMIT": int(rng.integers(0, params.N_LINES + 2)),
        "EQ_THR": int(rng.integers(0, 4000)),
        "CS_THR": int(rng.integers(50000, 65537)),
        "ISO_THR": int(rng.integers(0, 8000)),
        "MIN_AREA": int(rng.integers(0, 200)),
        "REF_ANGLE": int(rng.integers(0, 1 << 24)),
    }


def random_config(rng, params, frame_h):
    """random_regs with a random THRESHOLD (>= 1) and polarity, for frames of frame_h lines."""
    regs = random_regs(rng, params)
    regs.update(THRESHOLD=int(rng.integers(1, 256)), CTRL=int(rng.integers(0, 2)), FRAME_H=frame_h)
    return regs


def random_part(rng, w, h):
    """A random workpiece mask: polygon, ellipse with holes, or a blob cluster, inside a w x h frame."""
    m = np.zeros((h, w), np.uint8)
    kind = rng.integers(0, 3)
    cx, cy = rng.uniform(0.3, 0.7) * w, rng.uniform(0.3, 0.7) * h
    r = rng.uniform(0.15, 0.45) * min(w, h)
    if kind == 0:
        k = int(rng.integers(3, 9))
        ang = np.sort(rng.uniform(0, 2 * np.pi, k))
        rad = r * rng.uniform(0.4, 1.0, k)
        pts = np.stack([cx + rad * np.cos(ang), cy + rad * np.sin(ang)], 1)
        cv2.fillPoly(m, [np.round(pts * 16).astype(np.int32)], 255, cv2.LINE_8, 4)
    elif kind == 1:
        axes = (max(1, int(r)), max(1, int(r * rng.uniform(0.3, 1.0))))
        cv2.ellipse(m, (int(cx), int(cy)), axes, float(rng.uniform(0, 360)), 0, 360, 255, -1)
        for _ in range(int(rng.integers(0, 3))):
            hr = max(1, int(r * rng.uniform(0.05, 0.3)))
            cv2.circle(m, (int(cx + rng.uniform(-0.5, 0.5) * r), int(cy + rng.uniform(-0.3, 0.3) * r)), hr, 0, -1)
    else:
        for _ in range(int(rng.integers(1, 6))):
            c = (int(rng.uniform(0.2, 0.8) * w), int(rng.uniform(0.2, 0.8) * h))
            cv2.circle(m, c, max(1, int(r * rng.uniform(0.2, 0.6))), 255, -1)
    return m > 0


def gray_frame(rng, mask, regs):
    """Gray image of a mask with noise, binarised by regs' THRESHOLD/POLARITY to exactly that mask."""
    thr = regs["THRESHOLD"]
    hi = rng.integers(thr, 256, mask.shape)
    lo = rng.integers(0, thr, mask.shape) if thr > 0 else np.zeros(mask.shape, np.int64)
    part, back = (lo, hi) if regs["CTRL"] & 1 else (hi, lo)
    return np.where(mask, part, back).astype(np.uint8)


def random_frames(seed, count, params=None, max_size=96):
    """Constrained-random frames: random sizes (1x1 .. max_size), parts, gray levels and configurations."""
    params = params or Params()
    rng = np.random.default_rng(seed)
    events = []
    for _ in range(count):
        w = int(rng.integers(1, max_size + 1))
        h = int(rng.integers(1, max_size + 1))
        regs = random_config(rng, params, h)
        mask = random_part(rng, w, h) if min(w, h) >= 4 else rng.random((h, w)) < 0.5
        events += frame_events(gray_frame(rng, mask, regs), regs)
    return events


def parts_frames(seed, count, params=None, max_size=160):
    """Frames of several parts: 0 to MAX_PARTS + 1 random parts, lone-pixel specks, random MIN_BLOB."""
    params = params or Params()
    rng = np.random.default_rng(seed)
    events = []
    for _ in range(count):
        w, h = (int(v) for v in rng.integers(min(24, max_size), max_size + 1, 2))
        mask = np.zeros((h, w), bool)
        for _ in range(int(rng.integers(0, params.MAX_PARTS + 2)) if min(w, h) >= 10 else 0):
            pw, ph = int(rng.integers(4, w // 2)), int(rng.integers(4, h // 2))
            x, y = int(rng.integers(0, w - pw + 1)), int(rng.integers(0, h - ph + 1))
            mask[y:y + ph, x:x + pw] |= random_part(rng, pw, ph)
        mask |= rng.random((h, w)) < rng.choice([0.0, 0.002])
        regs = dict(random_config(rng, params, h), MIN_BLOB=int(rng.integers(0, 40)))
        events += frame_events(gray_frame(rng, mask, regs), regs)
    return events


def stress_frames():
    """The shapes that stress a labeller, one frame each: merges on the last line, spirals, nests."""
    frames = []
    comb = np.zeros((30, 81), bool)
    comb[1:29, 1:80:2] = True                                   # 40 teeth joined on their last line
    comb[28, 1:80] = True
    frames += [comb, comb[::-1].copy()]
    u = np.zeros((40, 60), bool)
    u[2:35, 4:10] = u[2:35, 50:56] = u[30:35, 4:56] = True
    frames += [u, u[::-1].copy()]
    spiral = np.zeros((64, 64), np.uint8)
    t = np.linspace(0, 6 * np.pi, 400)
    pts = np.stack([32 + np.linspace(2, 30, 400) * np.cos(t), 32 + np.linspace(2, 30, 400) * np.sin(t)], 1)
    cv2.polylines(spiral, [pts.astype(np.int32)], False, 1, 2)
    nested = np.zeros((70, 70), np.uint8)
    for r, v in ((30, 1), (22, 0), (12, 1), (5, 0)):
        cv2.circle(nested, (35, 35), r, v, -1)
    frames += [spiral > 0, nested > 0]
    return sum((frame_events(np.where(m, 200, 0).astype(np.uint8), {"MIN_BLOB": 1}) for m in frames), [])


def fault_cases(params=None):
    """One stream per fault of SPEC section 3.1 (name -> events); each ends with a clean frame."""
    params = params or Params()
    good = np.full((30, 40), 20, np.uint8)
    cv2.ellipse(good, (19, 14), (16, 9), 25.0, 0, 360, 220, -1)
    cv2.circle(good, (12, 12), 3, 20, -1)
    clean = frame_events(good)

    def beats(img, drop_last_at=None, extra_tlast=None):
        d, u, l = frame_beats(img)
        l = l.copy()
        if drop_last_at is not None:
            l[drop_last_at] = False
        if extra_tlast is not None:
            l[extra_tlast] = True
        return ("beats", d, u, l)

    w = good.shape[1]
    idle = ("beats", np.full(50, 200, np.uint8), np.zeros(50, bool), np.zeros(50, bool))
    wide = np.full((3, params.MAX_W + 5), 200, np.uint8)
    tall = np.full((params.MAX_H + 3, 2), 200, np.uint8)
    stripes = np.zeros((params.MAX_RUNS // 8 + 2, 32), np.uint8)
    stripes[:, ::2] = 200
    d, u, l = frame_beats(good)
    cut = len(d) // 2 + 3
    return {
        "short_line": [("write", "FRAME_H", 30), beats(good, extra_tlast=5 * w + 10)] + clean,
        "long_line": [("write", "FRAME_H", 30), beats(good, drop_last_at=7 * w - 1)] + clean,
        "sof_mid_line": [("write", "FRAME_H", 0), ("beats", d[:cut], u[:cut], l[:cut]), ("beats",) + frame_beats(good)]
                        + [("write", "FRAME_H", 30)] + clean,
        "truncated": [("write", "FRAME_H", 30), ("beats", d[:10 * w], u[:10 * w], l[:10 * w])] + clean,
        "missing_sof": [idle, ("write", "FRAME_H", 30), ("beats",) + frame_beats(good), idle] + clean,
        "oversize_width": frame_events(wide) + clean,
        "oversize_height": frame_events(tall, {"FRAME_H": 0}) + [("write", "FRAME_H", 30)] + clean,
        "table_full": frame_events(stripes) + clean,
        "empty": frame_events(np.zeros((20, 30), np.uint8)) + clean,
        "reset_mid_frame": [("write", "FRAME_H", 30), ("beats", d[:cut], u[:cut], l[:cut]), ("reset",),
                            ("beats", d[cut:], u[cut:], l[cut:]), ("write", "FRAME_H", 30)] + clean,
        "tiny_frames": sum((frame_events(np.full((1, 1), v, np.uint8), {"FRAME_H": 0}) for v in (0, 255, 255)), [])
                       + [("write", "FRAME_H", 30)] + clean,
    }


def scene_frames(shape, angles, sizes, seed=0):
    """Library workpieces rendered exactly (lirs.scene) on a canvas fitted around each part."""
    from ..scene import Placement, Scene, render

    rng = np.random.default_rng(seed)
    events = []
    for size in sizes:
        side = int(size * 1.25) + 8
        for angle in angles:
            x, y = side / 2 + rng.uniform(-2, 2), side / 2 + rng.uniform(-2, 2)
            image, _ = render(Scene(side, side, [Placement(shape, x, y, angle, size)], noise_sigma=4.0, seed=seed))
            events += frame_events(image)
    return events


def suite(level="quick", seed=1, params=None):
    """The vector suite (name -> events): library scenes, constrained-random frames and every fault."""
    from ..shapes import SHAPE_NAMES

    params = params or Params()
    full = level == "full"
    angles = (0.0, 37.3, 123.9, 250.55) if full else (37.3, 250.55)
    sizes = (60, 160) if full else (60,)
    cases = {f"scene_{name}": scene_frames(name, angles, sizes, seed) for name in SHAPE_NAMES}
    for k in range(10 if full else 2):
        cases[f"random_{k:02d}"] = random_frames(seed * 1000 + k, 100 if full else 50, params)
        cases[f"parts_{k:02d}"] = parts_frames(seed * 1000 + 500 + k, 40 if full else 20, params)
    cases["stress_shapes"] = stress_frames()
    cases.update({f"fault_{name}": ev for name, ev in fault_cases(params).items()})
    return cases
