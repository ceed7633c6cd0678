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


# REMC cameras: tilt (alpha, beta) in degrees, from a mild tilt to the strongest of SPEC 8
REMC_TILTS = {"mild": (3.0, -2.0), "tilt8": (8.0, 8.0), "tilt12": (12.0, -6.0), "tilt15": (15.0, 15.0)}


def remc_camera(tilt):
    """The tilted camera and the REMC matrix `lirs calibrate` finds for it from a rendered 9x6 chessboard."""
    from ..pose_error import tilted_camera
    from ..remc import calibrate
    from ..scene import render_chessboard

    pose = tilted_camera(*tilt)
    board, _ = render_chessboard(pose, (9, 6), 10.0, blur_sigma=0.7)
    return pose, calibrate(board, (9, 6))[0]


def remc_regs(a, origin, width, height):
    """The REMC registers of a width x height frame whose pixel (0, 0) is pixel `origin` of the image the
    matrix a corrects (as lirs.engines.remc_registers)."""
    from ..remc import to_registers

    ox, oy = origin
    return to_registers(np.asarray(a) @ np.array([[1.0, 0, ox], [0, 1.0, oy], [0, 0, 1.0]]), width, height)


def remc_identity_regs():
    """The REMC registers holding the identity (their reset values): REMC off."""
    from .remc import IDENTITY

    return {"REMC_" + k: v for k, v in IDENTITY.items()}


def camera_frames(rng, pose, a, shapes, sizes):
    """Library workpieces through the tilted camera, each frame the part's region of the camera image
    (a 4-pixel margin) with the matrix moved to the region's origin, and random ALPHA, ITER_LIMIT, EQ_THR."""
    from ..scene import Placement, Scene, render

    events = []
    for name in shapes:
        for size in sizes:
            x, y = rng.uniform(-30, 30, 2)
            scene = Scene(pose.width, pose.height, [Placement(name, x, y, float(rng.uniform(0, 360)), size)],
                          camera=pose, blur_sigma=0.7, noise_sigma=2.0, seed=int(rng.integers(1 << 16)))
            img, _ = render(scene)
            ys, xs = np.nonzero(img >= 128)
            x0, y0 = max(int(xs.min()) - 4, 0), max(int(ys.min()) - 4, 0)
            x1, y1 = min(int(xs.max()) + 5, img.shape[1]), min(int(ys.max()) + 5, img.shape[0])
            roi = img[y0:y1, x0:x1]
            regs = dict(remc_regs(a, (x0, y0), roi.shape[1], roi.shape[0]),
                        EQ_THR=int(rng.integers(0, 2000)), ALPHA=int(rng.integers(1, 1 << 23)) * 2 - 1,
                        ITER_LIMIT=int(rng.integers(1, 4)))
            events += frame_events(roi, regs)
    return events


def camera_parts_frames(rng, pose, a, count, params, max_size=300):
    """parts_frames placed at random origins of the tilted camera's image: several parts of several sizes
    per frame, specks, random configurations, the matrix moved to the frame's origin."""
    events = []
    for _ in range(count):
        w, h = (int(v) for v in rng.integers(24, max_size + 1, 2))
        mask = np.zeros((h, w), bool)
        for _ in range(int(rng.integers(1, params.MAX_PARTS + 2))):
            pw, ph = int(rng.integers(4, w // 2)), int(rng.integers(4, h // 2))
            x, y = int(rng.integers(0, w - pw + 1)), int(rng.integers(0, h - ph + 1))
            mask[y:y + ph, x:x + pw] |= random_part(rng, pw, ph)
        mask |= rng.random((h, w)) < rng.choice([0.0, 0.001])
        origin = (int(rng.integers(0, pose.width - w)), int(rng.integers(0, pose.height - h)))
        regs = dict(random_config(rng, params, h), MIN_BLOB=int(rng.integers(0, 20)),
                    **remc_regs(a, origin, w, h))
        events += frame_events(gray_frame(rng, mask, regs), regs)
    return events


def size_frames(a):
    """Parts of every size, from one pixel (s = 0) to a part across a 2048-pixel frame (s = 11); a = None:
    only the widest part, with a weak perspective."""
    small = np.zeros((40, 60), np.uint8)
    small[5, 5] = small[5, 20:22] = small[10:12, 30] = small[20, 40] = small[21, 41] = 255   # 1 and 2 pixels
    small[30:33, 5:8] = small[25:27, 15:45] = 255                                            # 3x3, a thin bar
    small[28:38, 50] = 255
    mid = np.zeros((160, 220), np.uint8)
    cv2.ellipse(mid, (60, 70), (50, 22), 30.0, 0, 360, 255, -1)
    cv2.rectangle(mid, (130, 20), (200, 60), 255, -1)
    cv2.circle(mid, (170, 120), 25, 255, -1)
    cv2.circle(mid, (178, 120), 8, 0, -1)
    big = np.zeros((720, 1100), np.uint8)                                                   # s = 10
    cv2.ellipse(big, (550, 360), (540, 330), 5.0, 0, 360, 255, -1)
    cv2.rectangle(big, (300, 200), (420, 330), 0, -1)
    edge = np.zeros((50, 80), np.uint8)                                                      # border parts
    edge[0:20, 0:30] = edge[30:50, 50:80] = 255
    bar = np.zeros((240, 2048), np.uint8)               # 2044 pixels long, the centroid near one end: s = 11
    bar[100:110, 2:2046] = 255
    cv2.circle(bar, (150, 120), 100, 255, -1)
    if a is None:       # the bar alone, with a perspective weak enough for s = 11 (|e| <= 1/8)
        a = [[1.02, 0.05, 3.0], [-0.03, 0.98, -5.0], [2.0 ** -17, -2.0 ** -18, 1.0]]
        return frame_events(bar, dict(remc_regs(a, (0, 0), bar.shape[1], bar.shape[0]), MIN_BLOB=1))
    events = []
    for img, origin in ((small, (700, 500)), (mid, (100, 900)), (big, (300, 250)), (edge, (1500, 20)),
                        (bar, (0, 500))):   # the camera's perspective leaves the bar beyond the range
        events += frame_events(img, dict(remc_regs(a, origin, img.shape[1], img.shape[0]), MIN_BLOB=1))
    return events


def remc_suite(seed=1, params=None):
    """The REMC suite (name -> events) for a core built with REMC = 1: the identity, the matrices of
    cameras tilted by up to 15 degrees, matrices changed between frames and within one, parts of every
    size, several parts per frame, parts beyond the correction's range and extreme registers."""
    from ..shapes import SHAPE_NAMES

    params = params or Params(REMC=1)
    rng = np.random.default_rng(seed * 1000 + 900)
    cams = {name: remc_camera(tilt) for name, tilt in REMC_TILTS.items()}
    cases = {}
    pose8, a8 = cams["tilt8"]
    ident = remc_identity_regs()
    cases["remc_identity"] = ([("write", k, v) for k, v in ident.items()] + parts_frames(seed * 1000 + 901, 8, params)
                              + scene_frames("plate", (37.3,), (60, 160), seed)
                              + [("write", k, v) for k, v in remc_regs(a8, (400, 300), 200, 200).items()]
                              + [("write", k, v) for k, v in ident.items()] + scene_frames("key", (250.55,), (160,)))
    for k, (name, (pose, a)) in enumerate(cams.items()):
        shapes = [SHAPE_NAMES[(3 * k + i) % len(SHAPE_NAMES)] for i in range(5)]
        cases[f"remc_{name}"] = (camera_frames(rng, pose, a, shapes, (15.0, 45.0))
                                 + camera_parts_frames(rng, pose, a, 6, params))
    # new matrices at every frame, a write within a frame (latched at the next SOF), frames closed by SOF,
    # and a reset (the registers back to the identity)
    img = np.zeros((120, 160), np.uint8)
    cv2.ellipse(img, (70, 60), (50, 25), 20.0, 0, 360, 255, -1)
    cv2.circle(img, (50, 55), 8, 0, -1)
    d, u, l = frame_beats(img)
    half = len(d) // 2
    switch = []
    for k, (pose, a) in enumerate(list(cams.values()) * 2):
        origin = (int(rng.integers(0, 1400)), int(rng.integers(0, 1100)))
        switch += [("write", r, v) for r, v in remc_regs(a, origin, 160, 120).items()]
        switch += [("write", "FRAME_H", 120 if k % 2 else 0), ("beats", d, u, l)]
    pose15, a15 = cams["tilt15"]
    switch += [("write", "FRAME_H", 0), ("beats", d[:half], u[:half], l[:half])]
    switch += [("write", r, v) for r, v in remc_regs(a15, (1400, 1000), 160, 120).items()]
    switch += [("beats", d[half:], u[half:], l[half:]), ("beats", d, u, l), ("reset",), ("write", "FRAME_H", 120),
               ("beats", d, u, l)]
    cases["remc_switch"] = switch
    cases["remc_sizes"] = size_frames(a15) + size_frames(cams["tilt12"][1]) + size_frames(None)
    # beyond the range: w < 1/4 right of u = 268 (the parts on the left are corrected), w < 1/4 everywhere
    # right of u = 167, |e| > 1/8 for large parts only (a31 = 2^-10), and a31 = -2^-9
    wide = np.zeros((200, 420), np.uint8)
    for x, r in ((40, 30), (150, 45), (300, 60), (380, 20)):
        cv2.circle(wide, (x, 100), r, 255, -1)
        cv2.rectangle(wide, (x - r // 2, 95), (x, 130), 0, -1)
    big = np.zeros((420, 620), np.uint8)
    cv2.ellipse(big, (310, 210), (300, 180), 15.0, 0, 360, 255, -1)
    cv2.circle(big, (200, 200), 40, 0, -1)
    cv2.circle(big, (560, 380), 12, 255, -1)
    cv2.circle(big, (560, 380), 4, 0, -1)
    # small parts along a frame where w falls to 0.24: the test of w(p) alone decides (|e| stays small)
    far = np.zeros((40, 2000), np.uint8)
    for x in (1500, 1800, 1850, 1875, 1900, 1950):
        cv2.circle(far, (x, 20), 3, 255, -1)
        far[20, x - 3:x] = 0
    rng_regs = []
    for a31, frame in ((-0.0028, wide), (-0.0045 / 2, wide), (2.0 ** -10, big), (-2.0 ** -9, wide),
                       (-0.76 / 1900, far)):
        rng_regs += frame_events(frame, {"REMC_A31": round(a31 * 2 ** 40) & 0xFFFFFFFF, "MIN_BLOB": 1})
    cases["remc_range"] = rng_regs
    cases["remc_table_full"] = [("write", k, v) for k, v in remc_regs(a8, (50, 50), 32, 600).items()] \
        + fault_cases(params)["table_full"]
    cases["remc_extreme"] = extreme_frames(rng, params)
    return cases


def extreme_frames(rng, params, count=24):
    """Registers at the ends of their ranges: linear coefficients up to +-8, offsets up to +-2^19 pixels
    (the corrected centroid clamped at both ends), mirrored and sheared maps, the strongest perspective
    in range, random matrices."""
    def s32(v):
        return int(v) & 0xFFFFFFFF

    fixed = [
        {"REMC_A11": (1 << 31) - 1, "REMC_A12": -(1 << 31), "REMC_A13": -(1 << 31), "REMC_A21": (1 << 31) - 1,
         "REMC_A22": (1 << 31) - 1, "REMC_A23": (1 << 31) - 1, "REMC_A31": 1 << 25, "REMC_A32": -(1 << 25)},
        {"REMC_A11": -(1 << 28), "REMC_A22": 1 << 28, "REMC_A13": (1 << 31) - 1, "REMC_A31": -(1 << 24)},
        {"REMC_A11": 0, "REMC_A12": 1 << 28, "REMC_A21": 1 << 28, "REMC_A22": 0, "REMC_A32": 1 << 26},
        {"REMC_A11": 3 << 27, "REMC_A12": -(5 << 26), "REMC_A21": 1 << 25, "REMC_A22": -(7 << 27),
         "REMC_A31": -(3 << 24), "REMC_A32": 3 << 24},
        {"REMC_A11": 0, "REMC_A21": 0, "REMC_A12": 1 << 28, "REMC_A22": 1 << 28},   # singular: every line al = 1
    ]
    events = []
    for k in range(count):
        w, h = (int(v) for v in rng.integers(40, 260, 2))
        mask = np.zeros((h, w), bool)
        for _ in range(int(rng.integers(1, 5))):
            pw, ph = int(rng.integers(4, w // 2)), int(rng.integers(4, h // 2))
            x, y = int(rng.integers(0, w - pw + 1)), int(rng.integers(0, h - ph + 1))
            mask[y:y + ph, x:x + pw] |= random_part(rng, pw, ph)
        if k < len(fixed):
            regs = dict(remc_identity_regs(), **fixed[k])
        else:                                   # random linear part and offsets, perspective up to ~2^-13
            regs = {f"REMC_A{i}{j}": int(rng.integers(-(1 << 31), 1 << 31)) for i in (1, 2) for j in (1, 2, 3)}
            regs.update({f"REMC_A3{j}": int(rng.integers(-(1 << 27), 1 << 27)) for j in (1, 2)})
        regs = {r: s32(v) for r, v in regs.items()}
        regs.update(random_config(rng, params, h), MIN_BLOB=1)
        events += frame_events(gray_frame(rng, mask, regs), regs)
    return events


def suite(level="quick", seed=1, params=None):
    """The vector suite (name -> events): library scenes, constrained-random frames and every fault;
    level "remc" is remc_suite, for a core built with REMC."""
    from ..shapes import SHAPE_NAMES

    if level == "remc":
        return remc_suite(seed, params)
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


def random_remc(rng, w, h):
    """REMC registers of a random correction the core holds over a w x h frame: near the identity, up to
    the perspective of a camera tilted ~15 degrees (lirs.remc.to_registers)."""
    from .. import remc
    from ..errors import LirsError

    while True:
        a = [[1 + rng.uniform(-0.08, 0.08), rng.uniform(-0.08, 0.08), rng.uniform(-40, 40)],
             [rng.uniform(-0.08, 0.08), 1 + rng.uniform(-0.08, 0.08), rng.uniform(-40, 40)],
             [rng.uniform(-4e-4, 4e-4), rng.uniform(-4e-4, 4e-4), 1.0]]
        try:
            return remc.to_registers(a, w, h)
        except LirsError:
            continue


def with_remc(events, rng):
    """The events with a write of a random correction (random_remc) before each frame's beats, the identity
    (REMC off) one frame in four."""
    from .remc import IDENTITY

    out = []
    for ev in events:
        if ev[0] == "beats":
            lines = max(1, int(np.count_nonzero(ev[3])))
            regs = ({"REMC_" + k: v for k, v in IDENTITY.items()} if rng.random() < 0.25
                    else random_remc(rng, max(1, len(ev[3]) // lines), lines))
            out += [("write", k, v) for k, v in regs.items()]
        out.append(ev)
    return out
