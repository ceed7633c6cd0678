# SPDX-License-Identifier: Apache-2.0
"""`lirs render`: synthetic test images with exact ground truth."""

import dataclasses

from ..camera import CameraPose, aimed_at, image_to_plane, pixel_scale
from ..errors import LirsError
from ..imagefile import check_writable
from . import finite, number_pair
from .calibrate import parse_pattern
from ..scene import Placement, Scene, load_truth, random_scene, render, render_chessboard, save
from ..shapes import SHAPE_NAMES


def register(sub):
    p = sub.add_parser("render", help="render flat parts with exact ground truth",
                       description="Render a synthetic gray image and write its ground truth beside it "
                                   "(same stem, .json). Positions and sizes are in pixels; with --tilt the parts "
                                   "lie on the work plane where the perpendicular camera would show them so.")
    p.add_argument("out", help="output PNG")
    p.add_argument("--scene", help="scene JSON (a truth file also works); replaces the other scene options")
    p.add_argument("--shape", choices=SHAPE_NAMES, help="part shape (default plate; random shapes with --parts)")
    p.add_argument("--size", type=finite, default=500.0, help="longest extent of the part in pixels")
    p.add_argument("--angle", type=finite, default=0.0, help="rotation, degrees counterclockwise on the screen")
    p.add_argument("--x", type=finite, help="centroid column (default image centre)")
    p.add_argument("--y", type=finite, help="centroid row (default image centre)")
    p.add_argument("--width", type=int, default=1628)
    p.add_argument("--height", type=int, default=1236)
    p.add_argument("--noise", type=finite, default=0.0, help="Gaussian noise sigma in gray levels")
    p.add_argument("--blur", type=finite, default=0.0, help="Gaussian blur sigma in pixels")
    p.add_argument("--parts", type=int, default=1, help="N > 1: random non-touching parts, sizes size/2..size")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--chessboard", metavar="COLSxROWS",
                   help="render a chessboard with this many inner corners (10 mm squares) instead of parts")
    p.add_argument("--tilt", help="camera tilt ALPHA,BETA in degrees, still aimed at the plane point "
                                   "the perpendicular camera sees at the image centre")
    p.set_defaults(func=run)


def _camera(args):
    alpha, beta = number_pair(args.tilt, "--tilt", "ALPHA,BETA in degrees") if args.tilt else (0.0, 0.0)
    return aimed_at(CameraPose(width=args.width, height=args.height, alpha_deg=alpha, beta_deg=beta))


def _on_plane(scene, camera):
    """The pixel scene moved onto the work plane where the perpendicular camera would show it unchanged."""
    ideal = CameraPose(width=scene.width, height=scene.height)
    parts = []
    for p in scene.parts:
        (x, y), = image_to_plane(ideal, [(p.x, p.y)])
        parts.append(dataclasses.replace(p, x=float(x), y=float(y), size=p.size / pixel_scale(ideal, (x, y))))
    return dataclasses.replace(scene, parts=parts, camera=camera)


def build_scene(args):
    if args.scene:
        return Scene.from_dict(load_truth(args.scene))
    look = dict(noise_sigma=args.noise, blur_sigma=args.blur, seed=args.seed)
    if args.parts > 1:
        shapes = (args.shape,) if args.shape else SHAPE_NAMES
        scene = random_scene(args.parts, args.width, args.height, shapes, (args.size / 2, args.size), **look)
    elif args.parts == 1:
        x = (args.width - 1) / 2 if args.x is None else args.x
        y = (args.height - 1) / 2 if args.y is None else args.y
        part = Placement(args.shape or "plate", x, y, args.angle, args.size)
        scene = Scene(args.width, args.height, [part], **look)
    else:
        raise LirsError("--parts must be at least 1")
    return _on_plane(scene, _camera(args)) if args.tilt else scene


def run(args):
    check_writable(args.out)
    if args.chessboard:
        image, truth = render_chessboard(_camera(args), parse_pattern(args.chessboard), 10.0,
                                         noise_sigma=args.noise, blur_sigma=args.blur, seed=args.seed)
    else:
        image, truth = render(build_scene(args))
    save(args.out, image, truth)
    print(f"wrote {args.out} and its .json: {truth['width']}x{truth['height']}, {len(truth['parts'])} part(s)")
    for i, p in enumerate(truth["parts"]):
        cx, cy = p["centroid_px"]
        print(f"  {i}: {p['shape']:<13} angle {p['angle_deg']:7.2f}  centroid ({cx:.3f}, {cy:.3f}) px  "
              f"area {p['area_px']:.1f} px")
    return 0
