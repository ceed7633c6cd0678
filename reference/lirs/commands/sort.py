# SPDX-License-Identifier: Apache-2.0
"""lirs sort: pick every part of a scene and turn it to a target pose (the paper's sorting cell)."""

from .. import jsonio
from ..errors import LirsError
from ..scene import SHAPE_NAMES, Scene, random_scene
from ..sort import sort_scene
from . import finite, number_pair
from .measure import add_engine_args, add_settings_args, measurer, settings


def make_scene(args):
    if args.scene:
        return Scene.from_dict(jsonio.load(args.scene, "scene"))
    if args.parts < 1:
        raise LirsError("--parts must be at least 1")
    shapes = args.shapes.split(",") if args.shapes else SHAPE_NAMES
    unknown = [s for s in shapes if s not in SHAPE_NAMES]
    if unknown:
        raise LirsError(f"unknown shape {unknown[0]!r}; known shapes: {', '.join(SHAPE_NAMES)}")
    size_range = number_pair(args.size_range, "--size-range", "two sizes MIN,MAX in px")
    return random_scene(args.parts, args.width, args.height, shapes=shapes, size_range=size_range, seed=args.seed,
                        noise_sigma=args.noise)


def _f(v, width, prec=3):
    return f"{'-':>{width}}" if v is None else f"{v:{width}.{prec}f}"


def run(args):
    if args.tol < 0:
        raise LirsError("--tol must be at least 0")
    cfg, pre = settings(args)
    measure = measurer(args, cfg, pre)
    rows, _, _ = sort_scene(make_scene(args), args.target, lambda g: measure(g, cfg))
    failed = [r for r in rows if r["residual"] is not None and abs(r["residual"]) > args.tol]
    unsorted = sum(not r["placed"] for r in rows)
    if args.json:
        print(jsonio.dumps(dict(target_deg=args.target, tolerance_deg=args.tol, parts=rows, failed=len(failed),
                                unsorted=unsorted)))
    else:
        print(f"target pose {args.target:g} deg, tolerance {args.tol:g} deg, {len(rows)} part(s)")
        print(f"{'#':>2} {'shape':<14} {'pick x':>9} {'pick y':>9} {'pose':>8} {'rotate':>8} {'after':>8} "
              f"{'residual':>9} {'true res':>9}  status")
        for i, r in enumerate(rows):
            pick = r["pick"] or (None, None)
            note = "ok" if r["placed"] else f"left unsorted: {r['reason']}"
            print(f"{i:>2} {r['shape'] or '?':<14} {_f(pick[0], 9, 2)} {_f(pick[1], 9, 2)} {_f(r['pose'], 8)} "
                  f"{_f(r['rotation'], 8)} {_f(r['after'], 8)} {_f(r['residual'], 9, 4)} "
                  f"{_f(r['true_residual'], 9, 4)}  {note}")
        print(f"{len(failed)} part(s) beyond the tolerance" if failed else "all sorted parts within the tolerance")
        if unsorted:
            print(f"{unsorted} part(s) left unsorted")
    return 1 if failed else 0


def register(sub):
    p = sub.add_parser("sort", help="simulate the sorting cell: pick, turn to a target pose, check",
                       description=__doc__)
    p.add_argument("--scene", metavar="JSON", help="scene file (lirs render format); default: a random scene")
    p.add_argument("--parts", type=int, default=5, help="parts in the random scene")
    p.add_argument("--shapes", metavar="LIST", help="comma-separated shapes for the random scene")
    p.add_argument("--size-range", default="200,400", metavar="MIN,MAX", help="part sizes (px), random scene")
    p.add_argument("--width", type=int, default=1628)
    p.add_argument("--height", type=int, default=1236)
    p.add_argument("--noise", type=finite, default=0.0, metavar="SIGMA")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--target", type=finite, default=0.0, metavar="DEG", help="pose every part must reach")
    p.add_argument("--tol", type=finite, default=0.5, metavar="DEG", help="largest residual allowed")
    p.add_argument("--json", action="store_true")
    add_settings_args(p)
    add_engine_args(p)
    p.set_defaults(func=run)
