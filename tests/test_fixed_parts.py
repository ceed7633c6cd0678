# SPDX-License-Identifier: Apache-2.0
"""part_label (SPEC 3.3) against OpenCV's 8-connected components: which parts, in which order, what
each record carries, on random frames and on the shapes that stress a streaming labeller."""

import cv2
import numpy as np
import pytest

from lirs.fixed.cases import frame_events, random_part
from lirs.fixed.layout import FLAGS
from lirs.fixed.params import Params
from lirs.fixed.parts import connect
from lirs.fixed.stream import line_runs

from components import expected_parts, moments_of
from test_fixed_model import run

MOMENTS = ("m00", "m10", "m01", "m20", "m11", "m02", "m30", "m21", "m12", "m03")


def records(mask, p=None, **regs):
    img = np.where(mask, 200, 0).astype(np.uint8)
    return [r.fields for r in run(frame_events(img, dict({"MIN_AREA": 0}, **regs)), p)]


def flag_names(f):
    return {name for name, bit in FLAGS.items() if f["flags"] >> bit & 1}


def check_frame(mask, p=None, min_blob=16):
    """Every kept part of the frame against its component: order, counts, box, moments."""
    p = p or Params()
    got = records(mask, p, MIN_BLOB=min_blob)
    want = expected_parts(mask, min_blob, p.MAX_PARTS, p.MAX_RUNS)
    assert len(got) == max(len(want.kept), 1)
    for k, f in enumerate(got):
        assert (f["part"], f["parts"], f["specks"], f["parts_dropped"]) == (k, len(want.kept), want.specks,
                                                                              want.dropped)
        assert ("parts_full" in flag_names(f)) == (want.dropped > 0)
        assert ("runs_full" in flag_names(f)) == want.full
    for f, part, cut in zip(got, want.kept, want.cut):
        assert ("table_full" in flag_names(f)) == cut
        ys, xs = np.nonzero(part)
        assert (f["xmin"], f["xmax"], f["ymin"], f["ymax"]) == (xs.min(), xs.max(), ys.min(), ys.max())
        assert {k: f[k] for k in MOMENTS} == moments_of(part)
    if not want.kept:
        assert flag_names(got[0]) >= {"empty"} and got[0]["m00"] == 0 and got[0]["xmax"] == 0
    return got, want


def blobs(rng, w, h, count):
    """count random parts (polygons, ellipses with holes, blob clusters) scattered over a w x h frame."""
    mask = np.zeros((h, w), bool)
    for _ in range(count):
        pw, ph = int(rng.integers(4, w // 2)), int(rng.integers(4, h // 2))
        x, y = int(rng.integers(0, w - pw + 1)), int(rng.integers(0, h - ph + 1))
        mask[y:y + ph, x:x + pw] |= random_part(rng, pw, ph)
    return mask


def test_connect_labels_runs_as_opencv_does():
    rng = np.random.default_rng(31)
    for _ in range(200):
        h, w = (int(v) for v in rng.integers(1, 60, 2))
        mask = rng.random((h, w)) < rng.uniform(0.1, 0.9)
        runs = line_runs(mask)
        part = connect(runs)
        _, lab = cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)
        y, a, _ = runs
        opencv = lab[y, a]
        # the same partition: each part is one OpenCV label and each label one part
        pairs = set(zip(part.tolist(), opencv.tolist()))
        assert len(pairs) == len(set(part.tolist())) == len(set(opencv.tolist()))
        assert all(part[k] <= k and part[part[k]] == part[k] for k in range(len(part)))   # the first run


@pytest.mark.parametrize("seed", range(4))
def test_random_frames_of_several_parts(seed):
    rng = np.random.default_rng(100 + seed)
    seen = set()
    for _ in range(60):
        w, h = (int(v) for v in rng.integers(24, 160, 2))
        mask = blobs(rng, w, h, int(rng.integers(0, 12)))
        mask |= rng.random((h, w)) < rng.choice([0, 0.01])      # specks
        p = Params(MAX_RUNS=int(rng.choice([4096, 300, 80])), MAX_PARTS=int(rng.integers(1, 10)))
        _, want = check_frame(mask, p, int(rng.integers(0, 60)))
        seen |= {("parts", min(len(want.kept), 2)), ("dropped", want.dropped > 0), ("specks", want.specks > 0),
                 ("full", want.full), ("cut", any(want.cut))}
    assert seen == {(k, v) for k in ("dropped", "specks", "full", "cut") for v in (False, True)} | \
        {("parts", n) for n in (0, 1, 2)}


@pytest.mark.parametrize("count", range(0, 18))
def test_one_to_max_parts_plus_one(count):
    """count separate squares: the first MAX_PARTS (16) to complete are kept, the rest counted."""
    mask = np.zeros((60, 200), bool)
    for k in range(count):
        y, x = 4 + 14 * (k % 4), 4 + 11 * (k // 4) + 3 * (k % 4)
        mask[y:y + 8, x:x + 6] = True
    got, want = check_frame(mask)
    assert len(want.kept) == min(count, 16) and want.dropped == max(count - 16, 0)


def test_completion_order_is_last_line_then_leftmost_pixel():
    mask = np.zeros((40, 40), bool)
    mask[20:30, 30:36] = True                        # ends on line 29, right
    mask[2:30, 10:16] = True                         # ends on line 29, left: before the one on the right
    mask[5:10, 20:26] = True                         # ends first, although it starts after the tall one
    mask[32:38, 1:8] = True                          # ends last
    got, _ = check_frame(mask)
    assert [(f["ymax"], f["xmin"]) for f in got] == [(9, 20), (29, 10), (29, 30), (37, 1)]


def test_diagonal_touch_joins_parts():
    """8-connectivity: pixels touching at a corner are one part; one pixel apart, two."""
    mask = np.zeros((20, 20), bool)
    mask[2:8, 2:8] = True
    mask[8:14, 8:14] = True                          # touches the first at (7, 7) - (8, 8)
    got, _ = check_frame(mask)
    assert len(got) == 1 and got[0]["m00"] == 72
    mask[8:14, 8:14] = False
    mask[8:14, 9:15] = True
    got, _ = check_frame(mask)
    assert len(got) == 2


def shapes():
    """Masks that stress a streaming labeller: merges late, many times, and nested parts."""
    out = {}
    u = np.zeros((40, 60), bool)
    u[2:35, 4:10] = u[2:35, 50:56] = u[30:35, 4:56] = True     # two arms joined on their last lines
    out["u"] = u
    inv = u[::-1].copy()                                         # the arms split from one bar
    out["inverted_u"] = inv
    comb = np.zeros((30, 81), bool)
    comb[1:29, 1:80:2] = True                                    # 40 teeth ...
    comb[28, 1:80] = True                                        # ... joined on the last line
    out["comb_merging_on_the_last_line"] = comb
    out["comb_with_spine_on_top"] = comb[::-1].copy()
    spiral = np.zeros((64, 64), np.uint8)
    pts = [(int(32 + r * np.cos(t)), int(32 + r * np.sin(t))) for t, r in zip(np.linspace(0, 6 * np.pi, 400),
                                                                          np.linspace(2, 30, 400))]
    cv2.polylines(spiral, [np.array(pts, np.int32)], False, 1, 2)
    out["spiral"] = spiral > 0
    stairs = np.zeros((40, 40), bool)
    for k in range(19):
        stairs[2 * k:2 * k + 2, 2 * k:2 * k + 3] = True          # a diagonal staircase of merges
    out["staircase"] = stairs
    nested = np.zeros((70, 70), bool)
    cv2.circle(nested.view(np.uint8), (35, 35), 30, 1, -1)
    cv2.circle(nested.view(np.uint8), (35, 35), 22, 0, -1)      # a ring: its hole is background ...
    cv2.circle(nested.view(np.uint8), (35, 35), 12, 1, -1)      # ... holding a part of its own
    cv2.circle(nested.view(np.uint8), (35, 35), 5, 0, -1)       # with a hole of its own
    out["nested"] = nested
    return out


@pytest.mark.parametrize("name", sorted(shapes()))
def test_stress_shapes(name):
    mask = shapes()[name]
    got, want = check_frame(mask, min_blob=1)
    assert len(want.kept) == {"nested": 2}.get(name, 1)


def test_nested_parts_complete_inner_first():
    got, _ = check_frame(shapes()["nested"])
    inner, ring = got
    assert inner["xmax"] - inner["xmin"] == 24 and ring["xmax"] - ring["xmin"] == 60
    assert flag_names(inner) == flag_names(ring) == {"centrosymmetric", "isotropic"}


def test_parts_on_the_frame_border():
    mask = np.zeros((30, 40), bool)
    mask[0:6, 10:20] = True                          # top edge
    mask[10:20, 0:5] = True                          # left edge
    mask[12:18, 15:25] = True                        # inside
    mask[24:30, 30:40] = True                        # bottom right corner
    got, _ = check_frame(mask)
    assert [("border" in flag_names(f)) for f in got] == [True, False, True, True]


def test_counters_reach_max_runs():
    """A part has a run, so specks and dropped parts stay below 2^16 as MAX_RUNS does."""
    p = Params(MAX_W=512, MAX_H=520, MAX_RUNS=65535, MAX_PARTS=1)
    mask = np.zeros((520, 512), bool)
    mask[::2, ::2] = True                            # 66 560 lone pixels: the table keeps 65 535
    got = records(mask, p, MIN_BLOB=2)
    assert (got[0]["specks"], got[0]["parts"]) == (65535, 0)
    assert {"runs_full", "empty"} <= flag_names(got[0])
    got = records(mask, p, MIN_BLOB=1)
    assert (got[0]["parts_dropped"], got[0]["parts"]) == (65534, 1)


def test_min_blob_zero_and_one_keep_every_part():
    mask = np.zeros((10, 10), bool)
    mask[2, 2] = mask[6, 6] = True
    for mb in (0, 1):
        got, _ = check_frame(mask, min_blob=mb)
        assert [f["m00"] for f in got] == [1, 1]
    got, _ = check_frame(mask, min_blob=2)
    assert got[0]["specks"] == 2 and got[0]["parts"] == 0
