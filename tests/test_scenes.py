# SPDX-License-Identifier: Apache-2.0
"""Workpiece library, scene rendering and ground truth (lirs.shapes, lirs.scene, `lirs render`)."""

import argparse
import json
import math

import numpy as np
import pytest

from lirs.angles import screen_angle
from lirs.camera import CameraPose, aimed_at
from lirs.commands import render as render_cmd
from lirs.errors import LirsError
from lirs.raster import coverage
from lirs.scene import Placement, Scene, load_truth, part_rings, random_scene, render, save
from lirs.shapes import SHAPE_NAMES, SYMMETRIES, anisotropy, get_shape, polygon_moments

PAPER_SHAPES = {"plate", "l_bracket", "tee", "key", "notched_disc", "crescent", "arrow", "rectangle", "ellipse",
                "disc", "s_shape", "parallelogram", "triangle", "blade3"}


def centred_coverage(shape, flip_x=False, flip_y=False):
    """Coverage of a shape with its centroid on a pixel centre, optionally mirrored."""
    n = int(2 * max(np.abs(np.concatenate(shape.rings)).max(), 1) + 8) | 1
    c = (n - 1) / 2
    rings = [np.c_[c + (-1 if flip_x else 1) * r[:, 0], c - (-1 if flip_y else 1) * r[:, 1]] for r in shape.rings]
    return coverage(rings, n, n)


def self_overlap(shape):
    """Area of the part overlapping its 180-degree rotation about the centroid, over its area."""
    cov = centred_coverage(shape)
    return np.minimum(cov, cov[::-1, ::-1]).sum() / cov.sum()


def test_library_holds_the_required_shapes():
    assert PAPER_SHAPES <= set(SHAPE_NAMES) and len(SHAPE_NAMES) >= 14
    with pytest.raises(LirsError):
        get_shape("sprocket", 100)
    with pytest.raises(LirsError):
        get_shape("plate", -5)


@pytest.mark.parametrize("name", SHAPE_NAMES)
def test_shape_is_centred_and_sized(name):
    s = get_shape(name, 250.0)
    m = polygon_moments(s.rings)
    pts = np.concatenate(s.rings)
    assert s.symmetry in SYMMETRIES
    assert abs(m["cx"]) < 1e-9 and abs(m["cy"]) < 1e-9
    assert abs(np.ptp(pts, axis=0).max() - 250.0) < 1e-9
    edges = np.concatenate([np.hypot(*(np.roll(r, -1, axis=0) - r).T) for r in s.rings])
    if len(pts) > 20:                        # parts with arcs: the arcs are finely polygonised
        assert np.median(edges) <= 0.5 + 1e-9
    # Scaling is exact: the area grows with the square of the size.
    assert abs(polygon_moments(get_shape(name, 500.0).rings)["area"] / m["area"] - 4.0) < 1e-3


@pytest.mark.parametrize("name", SHAPE_NAMES)
def test_shape_symmetry_and_measurability(name):
    s = get_shape(name, 300.0)
    aniso, overlap = anisotropy(polygon_moments(s.rings)), self_overlap(s)
    if s.symmetry == "centro":
        assert overlap > 1 - 1e-9
    else:
        assert overlap < 0.95
    if s.symmetry == "kfold3":
        assert aniso < 1e-6
    elif s.symmetry != "centro":
        assert aniso >= 0.1
    if s.symmetry == "mirror":
        cov = centred_coverage(s)
        assert any(np.abs(cov - centred_coverage(s, fx, fy)).max() < 1e-9 for fx, fy in ((True, False), (False, True)))


def test_polygon_moments_of_a_rectangle_with_a_hole():
    outer = np.array([[0, 0], [4, 0], [4, 2], [0, 2]], float)
    hole = np.array([[3, 0.5], [3, 1.5], [3.5, 1.5], [3.5, 0.5]], float)     # opposite orientation
    m = polygon_moments([outer, hole])
    area = 8 - 0.5
    cx = (8 * 2 - 0.5 * 3.25) / area
    mu20 = (4 ** 3 * 2 / 12 + 8 * (2 - cx) ** 2) - (0.5 ** 3 / 12 + 0.5 * (3.25 - cx) ** 2)
    assert m["area"] == pytest.approx(area) and m["cx"] == pytest.approx(cx) and m["cy"] == pytest.approx(1.0)
    assert m["mu20"] == pytest.approx(mu20) and m["mu11"] == pytest.approx(0.0, abs=1e-12)
    assert m["mu02"] == pytest.approx(4 * 8 / 12 - 0.5 * 1 / 12)


def test_rendered_image_matches_its_truth():
    scene = Scene(640, 480, [Placement("plate", 200.3, 180.7, 30.0, 220.0),
                             Placement("arrow", 470.1, 330.2, 145.0, 180.0)], background=20, foreground=240)
    img, truth = render(scene)
    assert img.shape == (480, 640) and img.dtype == np.uint8
    frac = (img.astype(np.float64) - 20) / 220
    ys, xs = np.mgrid[0:480, 0:640]
    for p, (x, y) in zip(truth["parts"], ((200.3, 180.7), (470.1, 330.2))):
        near = np.hypot(xs - x, ys - y) < 130
        area = frac[near].sum()
        assert abs(area - p["area_px"]) < 2.0           # gray rounding only (+-0.5 level on edge pixels)
        assert math.hypot((frac * xs)[near].sum() / area - x, (frac * ys)[near].sum() / area - y) < 0.02
        assert p["centroid_px"] == pytest.approx([x, y], abs=1e-9)
        assert not p["clipped"]
    assert truth["parts"][0]["symmetry"] == "mirror"
    # Angles are counterclockwise on the screen: the small hole of the plate (local +x) is up and to the right.
    small_hole = min(part_rings(scene.parts[0]), key=lambda r: polygon_moments([r])["area"])
    hx, hy = small_hole.mean(axis=0)
    assert screen_angle(hx - 200.3, hy - 180.7) == pytest.approx(30.0, abs=1e-6)


def test_camera_scene_truth_is_the_projected_polygon():
    cam = aimed_at(CameraPose(width=800, height=600, alpha_deg=7.0, beta_deg=-5.0))
    scene = Scene(800, 600, [Placement("key", 3.0, -2.0, 50.0, 40.0)], camera=cam)
    img, truth = render(scene)
    rings = part_rings(scene.parts[0], cam)
    m = polygon_moments(rings)
    p = truth["parts"][0]
    assert p["area_px"] == pytest.approx(m["area"]) and p["centroid_px"] == pytest.approx([m["cx"], m["cy"]])
    assert coverage(rings, 800, 600).sum() == pytest.approx(m["area"], rel=1e-12)
    # 40 mm at ~0.1 mm/px, seen obliquely: the area differs from the fronto-parallel one by a few percent.
    flat = polygon_moments(get_shape("key", 400.0).rings)["area"]
    assert 0.85 < p["area_px"] / flat < 1.15 and abs(p["area_px"] / flat - 1) > 1e-3
    assert truth["camera"]["alpha_deg"] == 7.0


def test_truth_json_round_trip(tmp_path):
    scene = random_scene(4, 900, 700, size_range=(120, 200), seed=5, noise_sigma=2.0, blur_sigma=0.8)
    img, truth = render(scene)
    save(tmp_path / "s.png", img, truth)
    back = load_truth(tmp_path / "s.png")
    assert back == json.loads(json.dumps(truth))
    img2, truth2 = render(Scene.from_dict(back))
    assert np.array_equal(img, img2) and truth2 == truth


def test_bad_truth_files_raise(tmp_path):
    (tmp_path / "bad.json").write_text("{not json")
    with pytest.raises(LirsError):
        load_truth(tmp_path / "bad.png")
    with pytest.raises(LirsError):
        load_truth(tmp_path / "missing.json")
    with pytest.raises(LirsError):
        Scene.from_dict({"width": 100, "height": 100, "parts": [{"shape": "plate", "x": 1, "y": 2, "spin": 3}]})
    with pytest.raises(LirsError):
        render(Scene(100, 100, [Placement("plate", 50, 50, 0, 40)], foreground=300))


def test_overlapping_or_touching_parts_are_rejected():
    rect = dict(shape="rectangle", angle_deg=0.0, size=40.0)     # 40 x 20 px
    with pytest.raises(LirsError, match="overlap"):
        render(Scene(200, 100, [Placement(x=50, y=50, **rect), Placement(x=80, y=50, **rect)]))
    with pytest.raises(LirsError, match="overlap or touch"):        # 0.6 px apart: the pixels would merge
        render(Scene(200, 100, [Placement(x=50, y=50, **rect), Placement(x=90.6, y=50, **rect)]))
    render(Scene(200, 100, [Placement(x=50.0, y=50, **rect), Placement(x=92.0, y=50, **rect)]))


def test_random_scene_is_seeded_and_renderable():
    a, b = random_scene(6, seed=11), random_scene(6, seed=11)
    assert a == b and a != random_scene(6, seed=12)
    img, truth = render(a)
    assert len(truth["parts"]) == 6 and not any(p["clipped"] for p in truth["parts"])
    with pytest.raises(LirsError):
        random_scene(40, 300, 300, size_range=(150, 200))


def test_noise_and_blur():
    scene = Scene(300, 200, [], background=100, noise_sigma=3.0, seed=4)
    img, _ = render(scene)
    assert abs(img.std() - 3.0) < 0.1
    assert np.array_equal(img, render(scene)[0])
    other = render(Scene(300, 200, [], background=100, noise_sigma=3.0, seed=5))[0]
    assert not np.array_equal(img, other)
    part = [Placement("rectangle", 150, 100, 0.0, 100.0)]
    sharp = render(Scene(300, 200, part))[0]
    soft = render(Scene(300, 200, part, blur_sigma=2.0))[0]
    row = soft[100].astype(int)
    assert np.abs(sharp.astype(int) - soft).max() > 50 and np.all(np.diff(row[90:110]) >= 0)
    assert abs(int(soft[100:].sum()) - int(sharp[100:].sum())) < 0.002 * int(sharp[100:].sum())


def run_render(tmp_path, *argv):
    parser = argparse.ArgumentParser()
    render_cmd.register(parser.add_subparsers())
    args = parser.parse_args(["render", str(tmp_path / "out.png"), *argv])
    assert args.func(args) == 0
    return load_truth(tmp_path / "out.png")


def test_render_command(tmp_path):
    t = run_render(tmp_path, "--shape", "crescent", "--size", "300", "--angle", "75", "--width", "800",
                   "--height", "600", "--noise", "1.5")
    (p,) = t["parts"]
    assert (t["width"], t["height"], t["noise_sigma"]) == (800, 600, 1.5)
    assert p["shape"] == "crescent" and p["centroid_px"] == pytest.approx([399.5, 299.5])
    t = run_render(tmp_path, "--parts", "5", "--size", "200", "--seed", "3")
    assert len(t["parts"]) == 5
    t = run_render(tmp_path, "--tilt", "6,4", "--x", "900")
    assert t["camera"]["alpha_deg"] == 6.0 and t["parts"][0]["size"] == pytest.approx(50.0)
    assert t["parts"][0]["centroid_px"][0] == pytest.approx(900, abs=40)
    with pytest.raises(LirsError):
        run_render(tmp_path, "--tilt", "6")
    t = run_render(tmp_path, "--chessboard", "9x6", "--tilt", "5,-3")
    assert len(t["chessboard"]["corners_px"]) == 54 and t["camera"]["beta_deg"] == -3.0
