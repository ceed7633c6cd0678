# SPDX-License-Identifier: Apache-2.0
"""Every command as a user meets it, one table of cases: clean refusals (one line on stderr, exit 2, the
limit named), batches that go on past a bad image, image formats, the trust rule in the output, JSON that
is always JSON."""

import json
import math
from dataclasses import dataclass

import cv2
import numpy as np
import pytest

from lirs import cli, remc
from lirs.angles import angle_diff
from lirs.camera import CameraPose, aimed_at
from lirs.config import LirsConfig
from lirs.imagefile import read_gray
from lirs.measure import measure_image
from lirs.scene import Placement, Scene, render, render_chessboard


def refuse(name):
    raise AssertionError(f"{name} in JSON output")


def strict_json(text):
    """JSON documents, one per line; NaN and Infinity are not JSON."""
    return [json.loads(line, parse_constant=refuse) for line in text.splitlines()]


def check_batch(out, files, tmp):
    assert [d["image"] for d in strict_json(out)] == [str(files["plate"]), str(files["ref"])]


def check_remc_fixed(out, files, tmp):
    (doc,) = strict_json(out)
    a = remc.load_matrix(files["remc_mild"])
    (want,) = measure_image(read_gray(files["plate"]), LirsConfig(), remc=a)
    (obj,) = doc["objects"]
    assert obj["status"] == want["status"] == []
    assert abs(angle_diff(obj["direction_deg"], want["direction_deg"])) < 0.01
    assert abs(obj["centroid"][0] - want["centroid"][0]) < 0.01 and abs(obj["centroid"][1] - want["centroid"][1]) < 0.01


def check_twelve_bit(out, files, tmp):
    (doc,) = strict_json(out)
    assert doc["bit_depth"] == 12 and doc["status"] == []
    (want,) = measure_image(read_gray(files["plate"]), LirsConfig())
    assert [o["moments"] for o in doc["objects"]] == [want["moments"]]


def check_stated_depth(out, files, tmp):
    (doc,) = strict_json(out)
    assert doc["bit_depth"] == 16 and doc["status"] == ["empty"]


def check_float_image(out, files, tmp):
    (doc,) = strict_json(out)
    (want,) = measure_image(read_gray(files["plate"]), LirsConfig())
    assert doc["bit_depth"] == 32 and [o["moments"] for o in doc["objects"]] == [want["moments"]]


def check_all_part(out, files, tmp):
    (doc,) = strict_json(out)
    (obj,) = doc["objects"]
    assert doc["status"] == [] and "border" in obj["status"] and obj["bbox"] == [0, 0, 119, 89]


def check_table_trust(out, files, tmp):
    """The table says ok only for a full answer: the part cut by the border has a rotation, but no ok."""
    rows = [line.split() for line in out.splitlines() if line.split()[0].isdigit()]
    assert [r[-1] for r in rows] == ["ok", "border"] and rows[1][-2] != "-"


def check_touching(out, files, tmp):
    (doc,) = strict_json(out)
    (obj,) = doc["objects"]
    assert "mismatch" in obj["status"] and obj["rotation_deg"] is not None


def check_zero_weights(out, files, tmp):
    (doc,) = strict_json(out)
    assert [o["status"] for o in doc["objects"]] == [["empty"]] and doc["objects"][0]["centroid"] is None


def check_overlays(out, files, tmp):
    for i in (0, 1):
        img = cv2.imread(str(tmp / f"ov-{i}.png"))
        assert img.shape == (400, 500, 3) and (img[:, :, 0] != img[:, :, 2]).any()


def check_sort(out, files, tmp):
    (doc,) = strict_json(out)
    rows = {r["shape"]: r for r in doc["parts"]}
    assert rows["plate"]["placed"] and abs(rows["plate"]["residual"]) < 0.5
    for shape, flag in (("key", "border"), ("rectangle", "centrosymmetric")):
        assert not rows[shape]["placed"] and rows[shape]["rotation"] is None and flag in rows[shape]["reason"]
    assert doc["unsorted"] == 2 and doc["failed"] == 0


def check_demo(out, files, tmp):
    for engine in ("float", "fixed"):
        img = cv2.imread(str(tmp / "demo" / f"overlay_{engine}.png"))
        assert img.shape == (400, 600, 3)
    report = json.loads((tmp / "demo" / "demo_results.json").read_text(), parse_constant=refuse)
    assert [len(report["engines"][e]["parts"]) for e in ("float", "fixed")] == [2, 2]
    assert "| fixed | plate |" in out


def rotation_against(ref_deg):
    """check: the rotation is the direction minus ref_deg, taken modulo 360 exactly, in every engine."""
    def check(out, files, tmp):
        (doc,) = strict_json(out)
        (obj,) = doc["objects"]
        assert abs(angle_diff(obj["rotation_deg"], obj["direction_deg"] - math.fmod(ref_deg, 360.0))) < 1e-3
    return check


def check_wide_part(out, files, tmp):
    assert [d["image"] for d in strict_json(out)] == [str(files["plate"])]


@dataclass
class Case:
    name: str
    argv: str                # {file} names a fixture file, {tmp} the test's folder
    status: int
    errors: tuple = ()       # text that each stderr line must hold, one line per entry
    check: object = None     # check(stdout, files, tmp)


CASES = [
    # settings: numbers finite, integers integers, values in range; the core's limits named
    Case("ref-angle-nan", "measure {plate} --ref-angle nan --json", 2, ("ref_angle_deg must be a finite number",)),
    Case("ref-angle-inf-fixed", "measure {plate} --ref-angle inf --engine fixed", 2, ("ref_angle_deg",)),
    Case("ref-angle-nan-fixed", "measure {plate} --ref-angle nan --engine fixed", 2, ("ref_angle_deg",)),
    Case("ref-angle-huge", "measure {plate} --ref-angle 1e20 --json", 0, (), rotation_against(1e20)),
    Case("ref-angle-huge-fixed", "measure {plate} --ref-angle 1e20 --json --engine fixed", 0, (),
         rotation_against(1e20)),
    Case("ref-angle-largest-fixed", "measure {plate} --ref-angle 1.7e308 --json --engine fixed", 0, (),
         rotation_against(1.7e308)),
    Case("alpha-nan", "measure {plate} --alpha nan", 2, ("alpha_deg must be a number in (0, 180)",)),
    Case("alpha-register", "measure {plate} --alpha 0.000001 --engine fixed", 2, ("24-bit ALPHA register",)),
    Case("lines-beyond-core", "measure {plate} --alpha 5 --iter-limit 8 --engine fixed", 2, ("N_LINES = 2",)),
    Case("iter-limit-register", "measure {plate} --iter-limit 256", 2, ("8-bit ITER_LIMIT register",)),
    Case("iter-limit-type", "measure {plate} --iter-limit 2.5", 2, ("invalid int value",)),
    Case("min-area-negative", "measure {plate} --min-area -5 --engine fixed", 2, ("32-bit MIN_AREA register",)),
    Case("levels-nan", "measure {plate} --mode subpixel --levels nan,200", 2, ("--levels",)),
    Case("levels-equal", "measure {plate} --mode subpixel --levels 100,100", 2, ("two different gray levels",)),
    Case("config-string", "measure {plate} --config {alpha_text}", 2, ("alpha_deg must be a number",)),
    Case("config-fraction", "measure {plate} --config {iter_fraction}", 2, ("iter_limit must be an integer",)),
    Case("config-null", "measure {plate} --config {area_null}", 2, ("min_area must be an integer",)),
    Case("config-bool", "measure {plate} --config {threshold_bool}", 2, ("threshold must be an integer",)),
    Case("config-nan", "measure {plate} --config {cs_nan}", 2, ("cs_thr must be a number in [0, 1]",)),
    Case("open-radius", "measure {plate} --open 100000", 2, ("open_px must be an integer in 0..64",)),
    Case("unknown-option", "measure {plate} --bogus", 2, ("unrecognized arguments: --bogus",)),
    Case("sort-target-inf", "sort --parts 3 --target inf", 2, ("argument --target: not a finite number",)),
    Case("sort-tol", "sort --parts 1 --tol -1", 2, ("--tol must be at least 0",)),
    Case("sweep-step-nan", "sweep --step nan", 2, ("argument --step: not a finite number",)),
    Case("sort-parts", "sort --parts 0", 2, ("--parts must be at least 1",)),
    Case("render-blur", "render {tmp}/o.png --blur 1e9", 2, ("blur_sigma must be a number in [0, 64]",)),
    Case("chessboard-noise", "render {tmp}/o.png --chessboard 9x6 --noise -3", 2,
         ("noise_sigma must be a finite number >= 0",)),
    Case("pose-error-blur", "pose-error --out {tmp}/pe --blur 1e9", 2, ("blur_sigma must be a number in [0, 64]",)),
    Case("tilt-horizon", "render {tmp}/o.png --tilt 90,0 --size 50", 2,
         ("the optical axis does not point at the work plane",)),
    Case("vectors-seed", "vectors {tmp}/v --seed -1", 2, ("seed must be an integer >= 0",)),
    Case("demo-engine", "demo --engines float,bogus --out {tmp}/d", 2, ("unknown engine 'bogus'",)),
    # paths: bad, unwritable, unknown extension
    Case("render-extension", "render {tmp}/out.txt", 2, ("unknown image extension '.txt'",)),
    Case("render-unwritable", "render /proc/lirs/out.png", 2, ("cannot write image /proc/lirs/out.png",)),
    Case("calibrate-out-folder", "calibrate {board} --out {tmp}", 2, ("Is a directory",)),
    Case("vectors-unwritable", "vectors /proc/lirs", 2, ("cannot use /proc/lirs",)),
    Case("pose-error-unwritable", "pose-error --out /proc/lirs", 2, ("cannot use /proc/lirs",)),
    Case("bench-unwritable", "bench --repeats 1 --width 200 --height 200 --size 100 --json /proc/lirs.json", 2,
         ("cannot write /proc/lirs.json",)),
    Case("overlay-extension", "measure {plate} --overlay {tmp}/o.txt", 2, ("unknown image extension",)),
    Case("overlay-unwritable", "measure {plate} --overlay /proc/lirs/o.png", 2, ("cannot write image",)),
    Case("reference-cut", "measure {plate} --reference {cut}", 2, ("no whole part",)),
    Case("sweep-out-file", "sweep --width 300 --height 300 --size 200 --step 120 --out {plate}", 2,
         ("cannot write the sweep results to",)),
    # unreadable inputs: images, references, matrices, configurations, scenes
    Case("image-missing", "measure {tmp}/missing.png", 2, ("No such file or directory",)),
    Case("image-truncated", "measure {truncated}", 2, ("(corrupt or not an image)",)),
    Case("image-garbage", "measure {garbage}", 2, ("cannot decode image",)),
    Case("image-zero-bytes", "measure {zero_bytes}", 2, ("is empty",)),
    Case("reference-garbage", "measure {plate} --reference {garbage}", 2, ("cannot decode image",)),
    Case("reference-blank", "measure {plate} --reference {blank}", 2, ("reference image has no whole part",)),
    Case("remc-bad-json", "measure {plate} --remc {bad_json}", 2, ("is not valid JSON",)),
    Case("remc-shape", "measure {plate} --remc {bad_shape}", 2, ("must be 3x3, not 2x2",)),
    Case("remc-singular", "measure {plate} --remc {singular}", 2, ("singular or ill-conditioned",)),
    Case("remc-missing", "measure {plate} --remc {tmp}/missing.json", 2, ("cannot read correction matrix",)),
    Case("remc-rtl", "measure {plate} --remc {remc_mild} --engine rtl --json", 0, (), check_remc_fixed),
    Case("remc-horizon-fixed", "measure {plate} --remc {remc_steep} --engine fixed", 2,
         ("< 1/4 inside the 500x400 frame, beyond the core's REMC range",)),
    Case("remc-coefficient-fixed", "measure {plate} --remc {remc_far} --engine fixed", 2,
         ("a31 = 0.01 lies outside the core's range",)),
    Case("remc-fixed", "measure {plate} --remc {remc_mild} --engine fixed --json", 0, (), check_remc_fixed),
    Case("config-bad-json", "measure {plate} --config {bad_json}", 2, ("is not valid JSON",)),
    Case("scene-bad-json", "sort --scene {bad_json}", 2, ("is not valid JSON",)),
    # option syntax and ranges
    Case("threshold-word", "measure {plate} --threshold lots", 2, ("--threshold takes a number 0..255 or otsu",)),
    Case("threshold-register", "measure {plate} --threshold 300", 2, ("8-bit THRESHOLD register), not 300",)),
    Case("cs-thr-range", "measure {plate} --cs-thr 1.5", 2, ("cs_thr must be a number in [0, 1], not 1.5",)),
    Case("levels-one", "measure {plate} --levels 30", 2, ("--levels takes LO,HI",)),
    Case("sweep-step-zero", "sweep --step 0", 2, ("a sweep needs step > 0",)),
    Case("sweep-tilt-one", "sweep --tilt 5", 2, ("--tilt takes ALPHA,BETA in degrees, not '5'",)),
    Case("sort-size-range", "sort --size-range a,b", 2, ("--size-range takes two sizes MIN,MAX",)),
    Case("bench-repeats", "bench --repeats 0", 2, ("--repeats must be at least 1",)),
    # batches go on past a bad image and exit 2 at the end
    Case("batch", "measure {plate} {tmp}/missing.png {garbage} {ref} --json", 2,
         ("missing.png: No such file", "cannot decode image"), check_batch),
    Case("batch-core-limit", "measure {wide} {plate} --engine fixed --json", 2,
         ("the image is 2100x40 px, larger than the core's MAX_W x MAX_H = 2048x2048; measure it part by part "
          "(--roi)",), check_wide_part),
    Case("batch-core-part-limit", "measure {wide} {plate} --engine fixed --roi --json", 2,
         ("2049x20 px, larger than the core's MAX_W x MAX_H = 2048x2048",), check_wide_part),
    Case("roi-float", "measure {plate} --roi", 2, ("--roi chooses how a core engine sees the image",)),
    # images
    Case("twelve-bit", "measure {p12} --json", 0, (), check_twelve_bit),
    Case("stated-depth", "measure {p12} --json --bit-depth 16", 1, (), check_stated_depth),
    Case("depth-exceeded", "measure {p12} --bit-depth 10", 2, ("holds the value 3520, beyond its 10-bit depth",)),
    Case("float-image", "measure {float01} --json", 0, (), check_float_image),
    Case("float-range", "measure {float255}", 2, ("as 0.0 black to 1.0 white",)),
    Case("multi-page", "measure {pages}", 2, ("has 2 pages",)),
    Case("signed-pixels", "measure {signed}", 2, ("int16 pixels",)),
    Case("all-part", "measure {white} --json", 0, (), check_all_part),
    # the trust rule in what the commands print and do
    Case("table-trust", "measure {ref} {cut} --ref-angle 0", 0, (), check_table_trust),
    Case("touching-parts", "measure {touching} --reference {ref} --json", 0, (), check_touching),
    Case("touching-parts-fixed", "measure {touching} --reference {ref} --json --engine fixed", 0, (), check_touching),
    Case("zero-weights", "measure {plate} --mode subpixel --levels 250,255 --json", 0, (), check_zero_weights),
    Case("overlay", "measure {plate} {cut} --overlay {tmp}/ov.png", 0, (), check_overlays),
    Case("sort-full-answers-only", "sort --scene {scene} --json", 0, (), check_sort),
    Case("demo", "demo --scene {small_scene} --engines float,fixed --out {tmp}/demo", 0, (), check_demo),
]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("cases")
    f = {}

    def image(name, img, ext=".png"):
        f[name] = d / f"{name}{ext}"
        assert cv2.imwrite(str(f[name]), img)

    plate = render(Scene(500, 400, [Placement("plate", 251.3, 198.6, 10.0, 300)]))[0]
    image("plate", plate)
    image("ref", render(Scene(500, 400, [Placement("plate", 240.0, 210.0, 0.0, 300)]))[0])
    image("cut", render(Scene(500, 400, [Placement("plate", 420.0, 200.0, 0.0, 300)]))[0])
    image("white", np.full((90, 120), 255, np.uint8))
    a = render(Scene(700, 400, [Placement("plate", 230, 200, 20, 300)]))[0]
    b = render(Scene(700, 400, [Placement("plate", 470, 200, 160, 300)]))[0]
    image("touching", np.maximum(a, b))
    wide = np.zeros((40, 2100), np.uint8)
    wide[10:30, 20:2069] = 220
    image("wide", wide)
    image("p12", plate.astype(np.uint16) << 4)
    image("float01", plate.astype(np.float32) / 255, ".tif")
    image("float255", plate.astype(np.float32), ".tif")
    image("signed", plate.astype(np.int16), ".tif")
    f["pages"] = d / "pages.tif"
    assert cv2.imwritemulti(str(f["pages"]), [plate, plate])
    image("board", render_chessboard(aimed_at(CameraPose(width=1000, height=800)), (9, 6), 8.0)[0])
    f["garbage"] = d / "garbage.png"
    f["garbage"].write_bytes(b"not an image" * 20)
    f["truncated"] = d / "truncated.png"
    f["truncated"].write_bytes(f["plate"].read_bytes()[:2000])
    f["zero_bytes"] = d / "zero_bytes.png"
    f["zero_bytes"].write_bytes(b"")
    image("blank", np.full((100, 120), 30, np.uint8))
    for name, text in (("bad_json", "{matrix: [1, 2"), ("bad_shape", '{"matrix": [[1, 0], [0, 1]]}'),
                       ("singular", "[[1, 2, 3], [2, 4, 6], [0, 0, 1]]"),
                       ("remc_mild", "[[1.01, 0.02, -3.0], [-0.01, 0.99, 2.0], [4e-5, -3e-5, 1.0]]"),
                       ("remc_steep", "[[1, 0, 0], [0, 1, 0], [-0.0019, 0, 1]]"),
                       ("remc_far", "[[1, 0, 0], [0, 1, 0], [0.01, 0, 1]]")):
        f[name] = d / f"{name}.json"
        f[name].write_text(text)
    for name, text in (("alpha_text", '{"alpha_deg": "x"}'), ("iter_fraction", '{"iter_limit": 2.5}'),
                       ("area_null", '{"min_area": null}'), ("threshold_bool", '{"threshold": true}'),
                       ("cs_nan", '{"cs_thr": NaN}')):
        f[name] = d / f"{name}.json"
        f[name].write_text(text)
    scene = Scene(900, 600, [Placement("plate", 400, 300, 40, 280), Placement("key", 40, 300, 0, 300),
                             Placement("rectangle", 720, 300, 20, 260)])
    f["scene"] = d / "scene.json"
    f["scene"].write_text(json.dumps(scene.to_dict()))
    small = Scene(600, 400, [Placement("plate", 170, 200, 40, 240), Placement("l_bracket", 440, 200, 130, 220)],
                  noise_sigma=2.0, blur_sigma=0.6)
    f["small_scene"] = d / "small_scene.json"
    f["small_scene"].write_text(json.dumps(small.to_dict()))
    return f


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_cli_case(case, files, tmp_path, capfd, monkeypatch):
    monkeypatch.chdir(tmp_path)
    argv = [a.format(tmp=tmp_path, **files) for a in case.argv.split()]
    try:
        status = cli.main(argv)
    except SystemExit as exc:            # argparse refusals
        status = exc.code
    out, err = capfd.readouterr()
    assert status == case.status, err
    lines = err.splitlines()
    assert len(lines) == len(case.errors), err
    for line, text in zip(lines, case.errors):
        assert line.startswith(f"lirs {argv[0]}: error: ") and text in line, line
    if case.check:
        case.check(out, files, tmp_path)
