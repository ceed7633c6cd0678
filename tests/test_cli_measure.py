# SPDX-License-Identifier: Apache-2.0
"""The measure, sweep, sort and bench commands as a user runs them: output, files, exit codes, bad input."""

import json
import subprocess
import sys

import cv2
import numpy as np
import pytest

from lirs.angles import angle_diff
from lirs.bench import bench_frame
from lirs.config import LirsConfig
from lirs.measure import measure_image
from lirs.scene import Placement, Scene, render


def lirs(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "lirs.cli", *map(str, args)], capture_output=True, text=True,
                          cwd=cwd, timeout=300)


def assert_clean_error(r):
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("lirs ") and "error:" in lines[0], r.stderr
    assert "Traceback" not in r.stderr


@pytest.fixture(scope="module")
def images(tmp_path_factory):
    d = tmp_path_factory.mktemp("img")
    paths = {}
    for name, angle in (("ref", 10.0), ("turned", 145.0)):
        img, _ = render(Scene(500, 400, [Placement("plate", 251.3, 198.6, angle, 300)]))
        paths[name] = d / f"{name}.png"
        cv2.imwrite(str(paths[name]), img)
    two, _ = render(Scene(700, 400, [Placement("key", 180, 200, 30, 250), Placement("plate", 520, 200, 200, 250)]))
    paths["two"] = d / "two.png"
    cv2.imwrite(str(paths["two"]), two)
    paths["blank"] = d / "blank.png"
    cv2.imwrite(str(paths["blank"]), np.full((100, 120), 30, np.uint8))
    paths["identity"] = d / "identity.json"
    paths["identity"].write_text(json.dumps({"matrix": np.eye(3).tolist()}))
    return paths


def test_json_rotation_against_reference(images):
    r = lirs("measure", images["turned"], "--reference", images["ref"], "--json", "--mode", "subpixel")
    assert r.returncode == 0, r.stderr
    (doc,) = [json.loads(line) for line in r.stdout.splitlines()]
    assert (doc["image"], doc["width"], doc["height"], doc["engine"], doc["mode"]) == \
        (str(images["turned"]), 500, 400, "float", "subpixel")
    (obj,) = doc["objects"]
    assert doc["status"] == [] and obj["status"] == []
    assert abs(angle_diff(obj["rotation_deg"], 135.0)) < 0.0005              # worst measured 0.00011
    assert obj["centroid"] == pytest.approx([251.3, 198.6], abs=0.001)     # worst measured 0.00015


def test_table_lists_every_part(images):
    r = lirs("measure", images["two"], images["ref"], "--ref-angle", "90", "--threshold", "otsu")
    assert r.returncode == 0, r.stderr
    assert "2 part(s)" in r.stdout and "1 part(s)" in r.stdout
    assert r.stdout.count(" ok") == 3


def test_options_take_effect_and_identity_remc_changes_nothing(images):
    """Non-default options change the separation line as they say; an identity REMC matrix changes nothing."""
    opts = ("--alpha", "60", "--iter-limit", "3", "--denoise", "median", "--json")
    plain = json.loads(lirs("measure", images["two"], "--json").stdout)["objects"]
    tuned = json.loads(lirs("measure", images["two"], *opts).stdout)["objects"]
    r = lirs("measure", images["two"], *opts, "--remc", images["identity"])
    assert r.returncode == 0, r.stderr
    remc = json.loads(r.stdout)["objects"]
    assert len(plain) == len(tuned) == len(remc) == 2
    for p, t, c in zip(plain, tuned, remc):
        assert angle_diff(p["lirs"]["line_deg"], p["axis_deg"] + 90 * p["lirs"]["n"], 180.0) == pytest.approx(0, abs=1e-9)
        assert angle_diff(t["lirs"]["line_deg"], t["axis_deg"] + 60 * t["lirs"]["n"], 180.0) == pytest.approx(0, abs=1e-9)
        assert c["direction_deg"] == pytest.approx(t["direction_deg"], abs=1e-9)
        assert c["lirs"]["areas"] == pytest.approx(t["lirs"]["areas"], rel=1e-12)


def test_blank_image_reports_empty(images):
    r = lirs("measure", images["blank"], "--json")
    assert r.returncode == 1
    doc = json.loads(r.stdout)
    assert doc["objects"] == [] and doc["status"] == ["empty"]
    assert "no part found" in lirs("measure", images["blank"]).stdout


def test_sweep_writes_csv_summary_and_plots(tmp_path):
    out = tmp_path / "sweep"
    r = lirs("sweep", "--width", 420, "--height", 420, "--size", 300, "--step", 30, "--mode", "subpixel",
             "--out", out)
    assert r.returncode == 0, r.stderr
    rows = (out / "sweep.csv").read_text().splitlines()
    assert rows[0] == "angle,truth,measured,error,time_ms,flags" and len(rows) == 13
    summ = json.loads((out / "summary.json").read_text())
    assert summ["frames"] == summ["measured"] == 12 and summ["max_abs_error_deg"] < 0.02
    for png in ("error.png", "time.png", "overlay.png"):
        assert (out / png).read_bytes()[:4] == b"\x89PNG"
    assert "max" in r.stdout and "rms" in r.stdout


def test_sort_succeeds_and_fails_on_tolerance():
    args = ["sort", "--parts", 4, "--width", 900, "--height", 700, "--shapes", "plate,key,l_bracket",
            "--target", 45, "--seed", 2]
    r = lirs(*args, "--json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert len(doc["parts"]) == 4 and doc["failed"] == 0
    assert all(abs(p["residual"]) < 0.5 for p in doc["parts"])
    assert lirs(*args, "--tol", 0).returncode == 1


def test_bench_table_and_json(tmp_path):
    out = tmp_path / "bench.json"
    r = lirs("bench", "--repeats", 2, "--json", out)
    assert r.returncode == 0, r.stderr
    assert "| float LIRS, binary |" in r.stdout and "| opencv" in r.stdout
    doc = json.loads(out.read_text())
    rows = {row["name"]: row for row in doc["results"]}
    assert list(rows)[1:] == ["float LIRS, binary", "float LIRS, subpixel"]
    for row in rows.values():
        assert 0 < row["min_ms"] <= row["median_ms"] and row["repeats"] == 2
        assert f"| {row['angle_deg']:.4f} | {row['median_ms']:.2f} | {row['min_ms']:.2f} |" in r.stdout
    # every timed row did the whole measurement: the bench plate at 37 degrees, against the float reference
    (obj,) = measure_image(bench_frame(), LirsConfig(), "subpixel")
    assert rows["float LIRS, subpixel"]["angle_deg"] == pytest.approx(obj["direction_deg"], abs=1e-9)
    assert abs(angle_diff(rows["float LIRS, binary"]["angle_deg"], obj["direction_deg"])) < 0.1
    axis = rows["opencv threshold + moments (axis only)"]["angle_deg"]
    assert abs(angle_diff(axis, obj["axis_deg"], 180.0)) < 0.1
