# SPDX-License-Identifier: Apache-2.0
"""Synthetic scenes with exact ground truth: flat parts rendered by exact area coverage.

Without a camera, placements are in pixels. With a camera (lirs.camera.CameraPose), placements lie on the work
plane in mm and every vertex goes through the plane-to-image homography before rasterising; straight edges
stay straight, so the projected polygon and therefore the ground truth remain exact.
Gray = background + (foreground - background) * coverage, then optional Gaussian blur and seeded Gaussian noise.
"""

import math
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

import cv2
import numpy as np

from . import jsonio
from .camera import CameraPose, chessboard, pixel_scale, project
from .config import Range
from .errors import LirsError
from .imagefile import write_image
from .raster import coverage, coverage_patch
from .shapes import SHAPE_NAMES, SHAPE_SYMMETRY, get_shape, polygon_moments

MAX_EDGE_PX = 0.5        # longest polygon edge along arcs, in image pixels


@dataclass
class Placement:
    shape: str
    x: float              # position of the part's area centroid (pixels, or mm on the work plane)
    y: float
    angle_deg: float = 0.0  # counterclockwise on the screen
    size: float = 300.0     # longest extent of the part, same unit as x and y


@dataclass
class Scene:
    width: int = 1628
    height: int = 1236
    parts: list = field(default_factory=list)
    background: int = 30
    foreground: int = 220
    noise_sigma: float = 0.0
    blur_sigma: float = 0.0
    seed: int = 0
    camera: CameraPose = None

    def to_dict(self):
        d = {f.name: getattr(self, f.name) for f in fields(self)}
        d["parts"] = [asdict(p) for p in self.parts]
        d["camera"] = self.camera.to_dict() if self.camera else None
        return d

    @classmethod
    def from_dict(cls, d):
        """A scene from its JSON form; a truth file is accepted too (its derived part fields are ignored)."""
        if not isinstance(d, dict):
            raise LirsError("a scene must be a JSON object")
        known = {f.name for f in fields(cls)}
        unknown = set(d) - known
        if unknown:
            raise LirsError(f"unknown scene keys: {', '.join(sorted(unknown))}")
        kw = dict(d)
        kw["camera"] = CameraPose.from_dict(d["camera"]) if d.get("camera") else None
        kw["parts"] = [_placement(p) for p in d.get("parts", [])]
        return cls(**kw)


_DERIVED = {"symmetry", "centroid_px", "area_px", "moments_px", "clipped"}


def _placement(p):
    if not isinstance(p, dict):
        raise LirsError("each part must be a JSON object")
    names = {f.name for f in fields(Placement)}
    unknown = set(p) - names - _DERIVED
    if unknown:
        raise LirsError(f"unknown part keys: {', '.join(sorted(unknown))}")
    if "shape" not in p or "x" not in p or "y" not in p:
        raise LirsError("each part needs at least shape, x and y")
    return Placement(**{k: v for k, v in p.items() if k in names})


MAX_SIDE = 16384          # a larger frame's coverage map alone takes gigabytes
SEED = Range(True, 0)
_SIGMA = Range(False, 0.0)
_BLUR = Range(False, 0.0, 64.0, limit="a wider blur washes out every part")
_LEVEL = Range(True, 0, 255)


def _check_noise(noise_sigma, blur_sigma, seed):
    _SIGMA.check("noise_sigma", noise_sigma)
    _BLUR.check("blur_sigma", blur_sigma)
    SEED.check("seed", seed)


def _check(scene):
    side = Range(True, 1, MAX_SIDE)
    side.check("width", scene.width)
    side.check("height", scene.height)
    for name in ("background", "foreground"):
        _LEVEL.check(name, getattr(scene, name))
    _check_noise(scene.noise_sigma, scene.blur_sigma, scene.seed)
    if scene.camera and (scene.camera.width, scene.camera.height) != (scene.width, scene.height):
        raise LirsError("the camera image size differs from the scene size")
    reach = 10.0 * max(scene.width, scene.height)        # farther or larger parts cannot be shown
    place, size = Range(False, -reach, reach), Range(False, 0.0, reach)
    for i, p in enumerate(scene.parts):
        if p.shape not in SHAPE_NAMES:
            raise LirsError(f"part {i}: unknown shape {p.shape!r}; known shapes: {', '.join(SHAPE_NAMES)}")
        for name in ("x", "y"):
            place.check(f"part {i} {name}", getattr(p, name))
        Range(False).check(f"part {i} angle_deg", p.angle_deg)
        size.check(f"part {i} size", p.size)


def part_rings(placement, camera=None):
    """Image-space rings (pixels) of one placed part."""
    max_edge = MAX_EDGE_PX
    if camera:
        max_edge /= pixel_scale(camera, (placement.x, placement.y))
    shape = get_shape(placement.shape, placement.size, max_edge)
    a = math.radians(placement.angle_deg)
    c, s = math.cos(a), math.sin(a)
    out = []
    for r in shape.rings:
        # Local y is up, the plane's y is down: rotate counterclockwise, then flip y.
        xy = np.c_[placement.x + c * r[:, 0] - s * r[:, 1], placement.y - (s * r[:, 0] + c * r[:, 1])]
        out.append(project(camera, xy) if camera else xy)
    return out


def compose(cov, background, foreground, noise_sigma=0.0, blur_sigma=0.0, seed=0):
    """Gray image from a coverage map: linear gray mix, optional blur and seeded noise, rounded to uint8."""
    gray = background + (foreground - background) * cov
    if blur_sigma > 0:
        gray = cv2.GaussianBlur(gray, (0, 0), blur_sigma, borderType=cv2.BORDER_REPLICATE)
    if noise_sigma > 0:
        gray = gray + np.random.default_rng(seed).normal(0.0, noise_sigma, gray.shape)
    return np.clip(np.rint(gray), 0, 255).astype(np.uint8)


def render(scene):
    """(uint8 image, truth dict) of a scene; overlapping or touching parts raise LirsError."""
    _check(scene)
    w, h = scene.width, scene.height
    cov = np.zeros((h, w))
    owner = np.zeros((h, w), dtype=np.int32)     # 1 + index of the part whose grown footprint is here
    truth = scene.to_dict()
    for i, p in enumerate(scene.parts):
        rings = part_rings(p, scene.camera)
        patch, x0, y0 = coverage_patch(rings, w, h)
        win = (slice(y0, y0 + patch.shape[0]), slice(x0, x0 + patch.shape[1]))
        foot = patch > 1e-9                     # above the rounding residue of the prefix sums
        hit = owner[win][foot]
        if hit.any():
            raise LirsError(f"parts {hit[hit > 0][0] - 1} and {i} overlap or touch")
        cov[win] += patch
        # Stamp the footprint grown by one pixel, so the next parts must keep at least a pixel of gap.
        ph, pw = patch.shape
        gy0, gx0 = max(y0 - 1, 0), max(x0 - 1, 0)
        gy1, gx1 = min(y0 + ph + 1, h), min(x0 + pw + 1, w)
        pad = np.zeros((gy1 - gy0, gx1 - gx0), np.uint8)
        pad[y0 - gy0:y0 - gy0 + ph, x0 - gx0:x0 - gx0 + pw] = foot
        region = owner[gy0:gy1, gx0:gx1]
        region[(cv2.dilate(pad, np.ones((3, 3), np.uint8)) > 0) & (region == 0)] = i + 1
        m = polygon_moments(rings)
        truth["parts"][i].update(
            symmetry=SHAPE_SYMMETRY[p.shape],
            centroid_px=[m["cx"], m["cy"]],
            area_px=m["area"],
            moments_px={k: m[k] for k in ("mu20", "mu11", "mu02")},
            clipped=bool(abs(patch.sum() - m["area"]) > 1e-6 * m["area"]))
    image = compose(cov, scene.background, scene.foreground, scene.noise_sigma, scene.blur_sigma, scene.seed)
    return image, truth


def render_chessboard(camera, pattern=(9, 6), square_mm=10.0, background=30, foreground=220, noise_sigma=0.0,
                      blur_sigma=0.0, seed=0):
    """(uint8 image, truth) of a chessboard on white paper lying on the work plane (lirs.camera.chessboard)."""
    _check_noise(noise_sigma, blur_sigma, seed)
    rings, corners = chessboard(camera, pattern[0], pattern[1], square_mm)
    cov = coverage(rings, camera.width, camera.height)
    image = compose(cov, background, foreground, noise_sigma, blur_sigma, seed)
    truth = dict(width=camera.width, height=camera.height, parts=[], background=background, foreground=foreground,
                 noise_sigma=noise_sigma, blur_sigma=blur_sigma, seed=seed, camera=camera.to_dict(),
                 chessboard=dict(pattern=list(pattern), square_mm=square_mm, corners_px=corners.tolist()))
    return image, truth


def random_scene(n_parts, width=1628, height=1236, shapes=SHAPE_NAMES, size_range=(150, 400), seed=0,
                 margin=8, **scene_kw):
    """A scene of n_parts non-touching parts with random shapes, sizes, positions and angles (pixels)."""
    SEED.check("seed", seed)
    if not 0 < size_range[0] <= size_range[1]:
        raise LirsError(f"the size range must be 0 < MIN <= MAX, not {size_range[0]:g},{size_range[1]:g}")
    rng = np.random.default_rng(seed)
    parts, discs = [], []
    for _ in range(n_parts):
        for _attempt in range(2000):
            name = str(rng.choice(shapes))
            size = float(rng.uniform(*size_range))
            radius = float(np.max(np.hypot(*np.concatenate(get_shape(name, size, 2.0).rings).T))) + 1.0
            if 2 * (radius + margin) >= min(width, height):
                continue
            x = float(rng.uniform(radius + margin, width - radius - margin))
            y = float(rng.uniform(radius + margin, height - radius - margin))
            if all(math.hypot(x - u, y - v) > radius + r + margin for u, v, r in discs):
                break
        else:
            raise LirsError(f"could not place {n_parts} parts of size {size_range} in {width}x{height}")
        discs.append((x, y, radius))
        parts.append(Placement(name, x, y, float(rng.uniform(0.0, 360.0)), size))
    return Scene(width, height, parts, seed=seed, **scene_kw)


def save(path_png, image, truth):
    """Write the image as PNG and the truth beside it as the same-stem .json."""
    write_image(path_png, image)
    jsonio.write(Path(path_png).with_suffix(".json"), truth)


def load_truth(path):
    """The truth dict of an image (path of the PNG or of its .json)."""
    p = Path(path).with_suffix(".json")
    d = jsonio.load(p, "ground truth")
    if not isinstance(d, dict) or not isinstance(d.get("parts"), list):
        raise LirsError(f"ground truth {p} has no parts list")
    return d
