# SPDX-License-Identifier: Apache-2.0
"""Every record field of the fixed model against an expectation computed without it (SPEC section 4).

From the binary mask alone: moments, box and run count by per-pixel sums; the centroid by exact rational
arithmetic (fractions) rounded as SPEC 4.2 says; the axis and c21 by atan2 of the exact central moments;
the overlap by a mirror count; the candidate lines in floating point through the exact centroid, their
sides by a per-pixel count, the direction from those sides' centroids; rotation as direction minus
REF_ANGLE; every post-frame flag by its definition. Run on the scene library and on random frames.
"""

import math
from fractions import Fraction

import numpy as np
import pytest

from lirs.fixed.cases import frame_events, gray_frame, random_config, random_part
from lirs.fixed.layout import FLAGS
from lirs.fixed.params import Params
from lirs.fixed.stream import default_regs
from lirs.scene import Placement, Scene, render
from lirs.shapes import SHAPE_NAMES
from components import expected_parts
from test_fixed_model import run

TURN = 1 << 24
DEG = TURN / 360.0
# angle bounds in degrees, each about 3x the worst measured over this file's frames (measured beside it)
AXIS_TOL = 5e-5      # worst 1.5e-5 (anisotropy > 0.05)
DIR_TOL = 6e-5       # worst 1.8e-5
C21_TOL = 6e-5       # worst 1.9e-5
LINE_EPS = 1e-5      # the 20-bit line may sit this far (radians) from theta + n alpha: such pixels are ambiguous


def records(img, regs, p):
    return [r.fields for r in run(frame_events(img, regs), p)]


def flags_of(f):
    return {name for name, bit in FLAGS.items() if f["flags"] >> bit & 1}


def ang_err(got, want_deg, period=360.0):
    """Difference of a binary angle from an angle in degrees, wrapped to +-period/2."""
    d = (got / DEG - want_deg) % period
    return min(d, period - d)


def central(m, xc, yc, p, q):
    """Exact central moment mu_pq from raw moments (binomial expansion about the rational centroid)."""
    return sum(math.comb(p, i) * math.comb(q, j) * (-xc) ** (p - i) * (-yc) ** (q - j) * m[f"m{i}{j}"]
               for i in range(p + 1) for j in range(q + 1))


def screen_deg(dx, dy_image):
    return math.degrees(math.atan2(-dy_image, dx)) % 360.0


def expect_frame(mask, regs, p):
    """The records a correct core must produce for this frame mask: one per kept part, or the empty one."""
    want = expected_parts(mask, regs["MIN_BLOB"], p.MAX_PARTS, p.MAX_RUNS)
    out = [expect(part, cut, regs, p) for part, cut in zip(want.kept, want.cut)]
    out = out or [expect(np.zeros_like(mask), False, regs, p)]
    for k, e in enumerate(out):
        e.update(part=k, parts=len(want.kept), specks=want.specks, parts_dropped=want.dropped)
        e["flags"] |= {name for name, on in (("parts_full", want.dropped), ("runs_full", want.full)) if on}
    return out


def expect(mask, full, regs, p):
    """The record of one part (its mask; full: it reaches the line where the table overflowed); 'ambiguous'
    names checks that float cannot decide."""
    h, w = mask.shape
    e = {"width": w, "height": h, "flags": set(), "ambiguous": set()}
    ys, xs = np.nonzero(mask)
    xs, ys = xs.astype(object), ys.astype(object)           # Python ints: exact at any size
    m = {f"m{i}{j}": int(sum(xs ** i * ys ** j)) if len(xs) else 0 for i in range(4) for j in range(4 - i)}
    e.update(m)
    n = m["m00"]
    e["n_runs"] = int((mask & ~np.pad(mask, ((0, 0), (1, 0)))[:, :-1]).sum())
    if full:
        e["flags"].add("table_full")
    if n < regs["MIN_AREA"]:
        e["flags"].add("too_small")
    if n == 0:
        e["flags"].add("empty")
        return e
    e.update(xmin=int(min(xs)), xmax=int(max(xs)), ymin=int(min(ys)), ymax=int(max(ys)))
    if e["xmin"] == 0 or e["ymin"] == 0 or e["xmax"] == w - 1 or e["ymax"] == h - 1:
        e["flags"].add("border")
    fx, fy = Fraction(m["m10"], n), Fraction(m["m01"], n)
    e["xc"], e["yc"] = math.floor(fx * 2 ** 16 + Fraction(1, 2)), math.floor(fy * 2 ** 16 + Fraction(1, 2))
    mu = {(a, b): central(m, fx, fy, a, b) for a, b in ((2, 0), (1, 1), (0, 2), (3, 0), (2, 1), (1, 2), (0, 3))}
    mu20, mu11, mu02 = (float(mu[k]) for k in ((2, 0), (1, 1), (0, 2)))
    e["axis_deg"] = math.degrees(0.5 * math.atan2(-2 * mu11, mu20 - mu02)) % 180.0
    re, im = mu[3, 0] + mu[1, 2], -(mu[2, 1] + mu[0, 3])
    e["c21_deg"] = math.degrees(math.atan2(float(im), float(re))) % 360.0 if (re or im) else 0.0
    aniso = e["aniso"] = math.hypot(mu20 - mu02, 2 * mu11) / (mu20 + mu02) if mu20 + mu02 else 0.0
    if abs(aniso - regs["ISO_THR"] / 2 ** 16) < 2e-6:
        e["ambiguous"].add("isotropic")
    elif aniso <= regs["ISO_THR"] / 2 ** 16:
        e["flags"].add("isotropic")
    if full:                                                  # no table walk: SPEC 4.5
        e.update(overlap=0, n_used=0, area_small=0, area_large=0, lirs=False)
        return e
    # mirror about the symmetry grid centre (cx2, cy2) = round(2 xc), round(2 yc), half up
    cx2, cy2 = (math.floor(Fraction(2 * c, 2 ** 16) + Fraction(1, 2)) for c in (e["xc"], e["yc"]))
    mx, my = cx2 - xs, cy2 - ys
    inside = (mx >= 0) & (my >= 0) & (mx < w) & (my < h)
    e["overlap"] = int(mask[my[inside].astype(int), mx[inside].astype(int)].sum())
    centro = e["overlap"] * 2 ** 16 >= regs["CS_THR"] * n
    if centro:
        e["flags"].add("centrosymmetric")
    # candidate lines through the exact centroid; sides by the sign of the normal distance
    x, y = xs.astype(float) - float(fx), ys.astype(float) - float(fy)
    radius = np.hypot(x, y)
    e["n_used"] = 0
    for i in range(1, min(max(regs["ITER_LIMIT"], 1), p.N_LINES) + 1):
        phi = math.radians(e["axis_deg"] + i * regs["ALPHA"] / DEG)
        dist = -math.sin(phi) * x + math.cos(phi) * -y         # screen direction (cos, sin), image y down
        # a pixel at the exact centroid lies on every line (F = 0 exactly); others must be clear of it
        if np.any((np.abs(dist) <= LINE_EPS * radius) & (radius > 0)):
            e["ambiguous"] |= {"split", "no_split"}
            return e
        sides = [(dist > 0) & (radius > 0), (dist < 0) & (radius > 0)]
        counts = [int(s.sum()) for s in sides]
        if min(counts) >= 1 and abs(counts[0] - counts[1]) * 2 ** 16 > regs["EQ_THR"] * n:
            small = sides[int(counts[1] < counts[0])]
            e.update(n_used=i, area_small=min(counts), area_large=max(counts),
                     dir_deg=screen_deg(x[small].mean(), y[small].mean()))
            break
    if e["n_used"] == 0:
        e.update(area_small=0, area_large=0)
        if not centro:
            e["flags"].add("no_split")
    e["lirs"] = e["n_used"] >= 1 and not centro
    return e


def check(f, e, regs):
    """Compare a record with its expectation, field by field."""
    exact = ["width", "height", "n_runs", "part", "parts", "specks", "parts_dropped"]
    exact += [k for k in e if k.startswith("m") and k[1:].isdigit()]
    exact += [k for k in ("xmin", "xmax", "ymin", "ymax", "xc", "yc", "overlap") if k in e]
    for k in exact:
        assert f[k] == e[k], k
    got = flags_of(f) - e["ambiguous"]
    assert got == e["flags"] - e["ambiguous"], "flags"
    if "empty" in e["flags"]:
        assert all(f[k] == 0 for k in ("xc", "yc", "axis", "direction", "rotation", "c21", "overlap", "n_used"))
        return
    # normalize (ref = T) leaves |(A - C, 2B)| = aniso * T about aniso * 2^28 LSB: a near-isotropic axis is coarse
    if e["aniso"] == 0:
        assert f["axis"] == 0, "axis of an isotropic part"
    else:
        assert ang_err(f["axis"], e["axis_deg"], 180.0) < AXIS_TOL + math.degrees(2 ** -27 / e["aniso"]), "axis"
    assert ang_err(f["c21"], e["c21_deg"]) < C21_TOL, "c21"
    if "split" in e["ambiguous"]:
        return
    for k in ("n_used", "area_small", "area_large"):
        assert f[k] == e[k], k
    if e["lirs"]:
        assert ang_err(f["direction"], e["dir_deg"]) < DIR_TOL, "direction"
        assert f["rotation"] == (f["direction"] - regs["REF_ANGLE"]) % TURN, "rotation"
    else:
        assert f["direction"] == f["axis"], "direction is the axis"
        assert f["rotation"] == (f["axis"] - regs["REF_ANGLE"]) % (TURN // 2), "rotation modulo 180"


def random_cases(seed, count, p, max_size=96):
    """Random parts (polygons, ellipses with holes, blob clusters) in random configurations."""
    rng = np.random.default_rng(seed)
    for _ in range(count):
        w, h = (int(v) for v in rng.integers(4, max_size + 1, 2))
        regs = dict(default_regs(), **random_config(rng, p, h))
        mask = random_part(rng, w, h)
        yield mask, gray_frame(rng, mask, regs), regs


# the small sets see frames beyond MAX_W x MAX_H (oversize) and tables beyond MAX_RUNS (table_full)
@pytest.mark.parametrize("seed, p, size", [(1, Params(), 200), (2, Params(64, 48, 40, 3), 72),
                                           (3, Params(128, 64, 60, 8), 140)])
def test_random_frames(seed, p, size):
    seen = set()
    for mask, img, regs in random_cases(seed, 150, p, size):
        clip = mask[:p.MAX_H, :p.MAX_W]
        want = expect_frame(clip, regs, p)
        got = records(img, regs, p)
        assert len(got) == len(want)
        for f, e in zip(got, want):
            if img.shape != clip.shape:
                e["flags"].add("oversize")
            check(f, e, regs)
            seen |= e["flags"] | {("lirs", e.get("lirs"))}
    # the run covered the interesting outcomes, not only one kind of frame
    small = {"table_full", "oversize"} if p.MAX_RUNS < 100 else set()
    assert {("lirs", True), ("lirs", False), "centrosymmetric", "no_split", "border"} | small <= seen


SCENE_POSES = [(name, angle, size) for name in SHAPE_NAMES for angle, size in ((31.7, 90), (204.2, 170))]


@pytest.mark.parametrize("name, angle, size", SCENE_POSES)
def test_scene_library(name, angle, size):
    """Library workpieces at non-zero offsets in a larger frame, with the default configuration."""
    rng = np.random.default_rng(int(angle * size))
    w, h = 3 * size, 2 * size + 40
    cx, cy = rng.uniform(0.6, 0.8) * w, rng.uniform(0.55, 0.7) * h
    img, _ = render(Scene(w, h, [Placement(name, cx, cy, angle, size)]))
    regs = dict(default_regs(), FRAME_H=h)
    (f,) = records(img, regs, Params())
    (e,) = expect_frame(img >= regs["THRESHOLD"], regs, Params())
    check(f, e, regs)
    assert e["xmin"] > size and e["ymin"] > 10
