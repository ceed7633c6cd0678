# SPDX-License-Identifier: Apache-2.0
"""The bit-exact fixed model against independent per-pixel evaluations (SPEC sections 3-4)."""

import ast
import math
from pathlib import Path

import cv2
import numpy as np
import pytest

from lirs.fixed import gen_layout
from lirs.fixed.cases import fault_cases, frame_events, gray_frame, random_config, random_frames, random_part
from lirs.fixed.core import Core
from lirs.fixed.layout import FLAGS
from lirs.fixed.params import Params
from lirs.fixed.post import unpack
from lirs.fixed.stream import binarize, default_regs
from lirs.fixed.vectors import read_case, write_case

from components import expected_parts, first_runs, moments_of

FIXED = Path(__file__).resolve().parents[1] / "reference" / "lirs" / "fixed"


def run(events, params=None, per_row=False):
    core = Core(params, per_row)
    out = []
    for ev in events:
        if ev[0] == "write":
            core.write(ev[1], ev[2])
        elif ev[0] == "reset":
            core.reset()
        else:
            out += core.feed(*ev[1:])
    return out


def flag_names(flags):
    return {name for name, bit in FLAGS.items() if flags >> bit & 1}


def random_cases(seed, count, max_size=96):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        w, h = (int(v) for v in rng.integers(8, max_size + 1, 2))
        regs = dict(default_regs(), **random_config(rng, Params(), h))
        mask = random_part(rng, w, h)
        yield mask, gray_frame(rng, mask, regs), regs


MOMENTS = ("m00", "m10", "m01", "m20", "m11", "m02", "m30", "m21", "m12", "m03")


def part_records(image, regs, mask, per_row=False):
    """(record, the part's mask) of every kept part: the model's records beside OpenCV's components."""
    results = run(frame_events(image, regs), per_row=per_row)
    want = expected_parts(mask, regs["MIN_BLOB"])
    assert len(results) == max(len(want.kept), 1)
    return list(zip(results, want.kept))


def test_part_moments_equal_opencv_moments():
    checked = 0
    for mask, image, regs in random_cases(1, 200):
        for r, part in part_records(image, regs, mask):
            m = cv2.moments(part.astype(np.uint8), binaryImage=True)
            for k in MOMENTS:
                assert r.fields[k] == m[k], k
            checked += 1
    assert checked > 200


def test_binarize_reproduces_the_mask():
    for mask, image, regs in random_cases(2, 50):
        assert np.array_equal(binarize(image, regs), mask)


def test_split_closed_form_equals_per_pixel_sign_count():
    """Thousands of random parts and lines: the per-run closed form equals sign(F) evaluated per pixel."""
    checked = 0
    for mask, image, regs in random_cases(3, 1500):
        for r, part in part_records(image, regs, mask):
            if "lines" in r.inter:
                checked += check_split(r, part)
    assert checked > 2000


def check_split(r, part):
    n, m10, m01 = r.fields["m00"], r.fields["m10"], r.fields["m01"]
    ys, xs = np.nonzero(part)
    for line, split in zip(r.inter["lines"], r.inter["splits"]):
        f = [line["S"] * (m10 - n * int(x)) + line["C"] * (m01 - n * int(y)) for x, y in zip(xs, ys)]
        f = np.array([(v > 0) - (v < 0) for v in f])
        for side, sign in (("P", 1), ("Q", -1)):
            sel = f == sign
            assert split["N" + side] == int(sel.sum())
            assert split["X" + side] == int(xs[sel].sum())
            assert split["Y" + side] == int(ys[sel].sum())
    return len(r.inter["lines"])


def test_overlap_equals_per_pixel_mirror_count():
    """The mirror count of SPEC 4.5 over the part's own pixels: another part's pixels do not count."""
    checked = 0
    for mask, image, regs in random_cases(4, 300):
        for r, part in part_records(image, regs, mask):
            if "centroid" not in r.inter:
                continue
            cx2, cy2 = r.inter["centroid"]["cx2"], r.inter["centroid"]["cy2"]
            ys, xs = np.nonzero(part)
            mx, my = cx2 - xs, cy2 - ys
            inside = (mx >= 0) & (my >= 0) & (mx < mask.shape[1]) & (my < mask.shape[0])
            assert r.fields["overlap"] == int(part[my[inside], mx[inside]].sum())
            checked += 1
    assert checked > 250


def test_per_row_split_sums_equal_per_pixel_row_counts():
    """The per-line split sums (the hardware's intermediate values) row by row against sign(F) per pixel."""
    checked = 0
    for mask, image, regs in random_cases(5, 40):
        for r, part in part_records(image, regs, mask, per_row=True):
            if "lines" not in r.inter:
                continue
            n, m10, m01 = r.fields["m00"], r.fields["m10"], r.fields["m01"]
            ys, xs = np.nonzero(part)
            for line, rows in zip(r.inter["lines"], r.inter["split_rows"]):
                f = np.array([line["S"] * (m10 - n * int(x)) + line["C"] * (m01 - n * int(y)) for x, y in zip(xs, ys)])
                for side, sel in (("P", f > 0), ("Q", f < 0)):
                    want = np.zeros(mask.shape[0], np.int64)
                    np.add.at(want, ys[sel], 1)
                    assert np.array_equal(rows["N" + side], want)
                    want[:] = 0
                    np.add.at(want, ys[sel], xs[sel])
                    assert np.array_equal(rows["X" + side], want)
                    assert np.array_equal(rows["Y" + side], np.arange(mask.shape[0]) * rows["N" + side])
                checked += 1
    assert checked > 40


def test_chunking_does_not_change_records():
    """Beats fed in random chunks (lines split anywhere) give the same records as whole frames."""
    events = random_frames(6, 60) + sum(fault_cases().values(), [])
    want = [r.words for r in run(events)]
    rng = np.random.default_rng(6)
    chunked = []
    for ev in events:
        if ev[0] != "beats":
            chunked.append(ev)
            continue
        cuts = np.sort(rng.integers(0, len(ev[1]) + 1, int(rng.integers(0, 6))))
        for a, b in zip(np.r_[0, cuts], np.r_[cuts, len(ev[1])]):
            chunked.append(("beats",) + tuple(x[a:b] for x in ev[1:]))
    assert [r.words for r in run(chunked)] == want


EXPECTED_FAULT_FLAGS = {
    # case: flags every record must carry, record by record (the last record is always the clean frame)
    "short_line": [{"bad_line"}, {"no_sof"}],
    "long_line": [{"bad_line", "truncated"}, set()],
    "sof_mid_line": [{"bad_line"}, set(), set()],
    "truncated": [{"truncated"}, set()],
    "missing_sof": [{"no_sof"}, {"no_sof"}],
    "oversize_width": [{"oversize", "border"}, set()],
    "oversize_height": [{"oversize", "border"}, set()],
    "table_full": [{"table_full", "runs_full", "border"}] * 16 + [set()],    # 16 stripes, each cut by the table
    "empty": [{"empty", "too_small"}, set()],
    "reset_mid_frame": [{"no_sof"}],
    "tiny_frames": [{"empty", "too_small"}] * 3 + [set()],       # a lone pixel is a speck
}
STREAM_FLAGS = {"bad_line", "truncated", "no_sof", "oversize", "table_full", "empty", "parts_full", "runs_full"}


@pytest.mark.parametrize("name", sorted(EXPECTED_FAULT_FLAGS))
def test_fault_outcomes(name):
    results = run(fault_cases()[name])
    want = EXPECTED_FAULT_FLAGS[name]
    assert len(results) == len(want)
    for r, flags in zip(results, want):
        got = flag_names(r.fields["flags"])
        assert flags <= got
        assert got & STREAM_FLAGS <= flags
    clean = results[-1].fields
    assert clean["width"] == 40 and clean["height"] == 30 and clean["m00"] > 300 and clean["n_used"] == 1


def test_oversize_keeps_the_accepted_part():
    p = Params(MAX_W=16, MAX_H=16)
    img = np.full((20, 24), 255, np.uint8)
    r = run(frame_events(img), p)[0]
    assert (r.fields["width"], r.fields["height"], r.fields["m00"]) == (16, 16, 256)
    assert "oversize" in flag_names(r.fields["flags"])


def test_table_full_cuts_only_the_parts_at_the_overflow():
    """A part far above the line where the table overflowed is measured in full; one on it is table_full,
    with the moments and box of its stored runs and the axis as its direction."""
    p = Params(MAX_RUNS=40)
    img = np.zeros((40, 30), np.uint8)
    img[2:12, 2:5] = img[9:12, 2:10] = 255          # part 0, an L: 10 runs, all stored
    img[14, 3:27] = 255                              # part 1: 1 + 23 x 2 runs, 30 stored
    img[15:38, 3:11] = img[15:38, 15:27] = 255
    mask = img > 0
    recs = [r.fields for r in run(frame_events(img, {"MIN_AREA": 0}), p)]
    assert [(f["part"], f["parts"]) for f in recs] == [(0, 2), (1, 2)]
    a, b = recs
    assert flag_names(a["flags"]) == {"runs_full"} and a["n_runs"] == 10 and a["m00"] == 45 and a["n_used"] >= 1
    stored, y_f = first_runs(mask, 40)
    stored[:13] = False
    assert y_f == 29 and flag_names(b["flags"]) == {"runs_full", "table_full"} and b["n_runs"] == 30
    assert {k: b[k] for k in MOMENTS} == moments_of(stored)
    assert (b["xmin"], b["xmax"], b["ymin"], b["ymax"]) == (3, 26, 14, 29)
    assert b["direction"] == b["axis"] and b["overlap"] == 0 and b["n_used"] == 0


def test_extreme_frames_stay_within_widths():
    """Every stated width holds on the frames that maximise the moments (the model checks each value)."""
    for p in (Params(16, 16, 64, 1), Params(64, 32, 256, 4), Params()):
        w, h = p.MAX_W, p.MAX_H
        skew = np.zeros((h, w), np.uint8)
        skew[:, :2] = 255
        skew[-1, -1] = 255
        corner = np.zeros((h, w), np.uint8)
        corner[-1, -1] = corner[0, 0] = 255
        corner[: h // 8, : w // 8] = 255
        for img in (np.full((h, w), 255, np.uint8), skew, corner, skew[::-1, ::-1].copy()):
            recs = run(frame_events(img, {"MIN_BLOB": 1}), p)
            parts = expected_parts(img > 127, 1).kept
            assert len(recs) == len(parts)
            for r, part in zip(recs, parts):
                ys, xs = (v.astype(np.int64) for v in np.nonzero(part))     # < 2^55 at 2048 x 2048
                for k in MOMENTS:
                    assert r.fields[k] == int((xs ** int(k[1]) * ys ** int(k[2])).sum()), k
        # the full frame reaches every moment width but the bits SPEC 2 drops (1/(p+1) (q+1) and the sign)
        full = run(frame_events(np.full((h, w), 255, np.uint8)), p)[0].fields
        for k in MOMENTS:
            slack = math.ceil(math.log2((int(k[1]) + 1) * (int(k[2]) + 1))) + 1
            assert full[k].bit_length() >= p.MW(int(k[1]), int(k[2])) - slack, k


def test_record_pack_round_trip():
    for r in run(random_frames(8, 20)):
        assert unpack(r.words) == r.fields


def test_vector_files_round_trip(tmp_path):
    events = random_frames(9, 10) + fault_cases()["missing_sof"] + fault_cases()["reset_mid_frame"]
    results = write_case(tmp_path, "case", events)
    params, replay, records = read_case(tmp_path / "case.vec")
    assert params == Params()
    assert records == [r.words for r in results] == [r.words for r in run(replay)]


def test_layout_outputs_are_generated_from_the_toml():
    assert gen_layout.main(["--check"]) == 0


FIXED_PATH = ["params.py", "cordic.py", "stream.py", "post.py", "core.py"]


@pytest.mark.parametrize("module", FIXED_PATH)
def test_fixed_path_has_no_floating_point(module):
    tree = ast.parse((FIXED / module).read_text())
    for node in ast.walk(tree):
        assert not (isinstance(node, ast.Constant) and isinstance(node.value, float)), f"float literal line {node.lineno}"
        assert not isinstance(node, ast.Div), f"true division line {node.lineno}"
        if isinstance(node, ast.Name):
            assert node.id not in ("float", "math"), f"{node.id} line {node.lineno}"
        if isinstance(node, ast.Attribute):
            assert not node.attr.startswith("float"), f"{node.attr} line {node.lineno}"
