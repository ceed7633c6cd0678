# SPDX-License-Identifier: Apache-2.0
"""lirs demo: the sorting cell of section 5 on the bundled scene, measured by every engine; beside the
table, one annotated image per engine (lirs.overlay)."""

import time
from pathlib import Path

from .. import jsonio, overlay
from ..angles import angle_diff
from ..config import LirsConfig
from ..errors import LirsError
from ..scene import Scene, load_truth, render, save
from ..sort import sort_scene
from . import finite
from .measure import ENGINES

SCENE = Path(__file__).resolve().parents[1] / "data" / "demo_scene.json"


def register(sub):
    p = sub.add_parser("demo", help="sort the bundled scene with every engine and compare with the truth")
    p.add_argument("--out", default="build/demo", help="folder for the image, its truth, the overlays and the results")
    p.add_argument("--scene", default=str(SCENE), help="scene JSON (default: the bundled one)")
    p.add_argument("--engines", default="float,subpixel,fixed,rtl",
                   help="comma-separated: float (binary), subpixel (float, gray-level moments), fixed, rtl, hls")
    p.add_argument("--target", type=finite, default=0.0, help="target pose angle of every part, degrees")
    p.set_defaults(func=run)


def measurer(engine, cfg):
    if engine in ("float", "subpixel"):
        from ..measure import measure_image
        mode = "binary" if engine == "float" else "subpixel"
        return lambda gray: measure_image(gray, cfg, mode=mode)
    from .. import engines
    return lambda gray: engines.measure_image(gray, cfg, engine)


def run(args):
    names = args.engines.split(",")
    unknown = sorted(set(names) - {"subpixel", *ENGINES})
    if unknown:
        raise LirsError(f"unknown engine {unknown[0]!r} (choose from subpixel, {', '.join(ENGINES)})")
    out = Path(args.out)
    scene = Scene.from_dict(load_truth(args.scene))
    gray, truth = render(scene)
    save(out / "demo.png", gray, truth)
    cfg = LirsConfig()
    report = {"scene": str(args.scene), "target_deg": args.target, "engines": {}}
    print(f"scene {args.scene}: {len(scene.parts)} parts, {scene.width}x{scene.height}; target pose {args.target} deg")
    print("| engine | part | true pose | measured pose | error (deg) | rotate by | residual (deg) | status |")
    print("| --- | --- | ---: | ---: | ---: | ---: | ---: | --- |")
    for engine in names:
        t0 = time.perf_counter()
        rows, _, objects = sort_scene(scene, args.target, measurer(engine, cfg))
        seconds = time.perf_counter() - t0
        for row in rows:
            part = None if row["part"] is None else scene.parts[row["part"]]
            if part is not None and row["pose"] is not None:
                row["error"] = angle_diff(row["pose"], part.angle_deg)
            fmt = lambda v: "-" if v is None else f"{v:.3f}"
            print(f"| {engine} | {row['shape']} | {fmt(part.angle_deg if part else None)} | {fmt(row['pose'])} | "
                  f"{fmt(row.get('error'))} | {fmt(row['rotation'])} | {fmt(row['residual'])} | "
                  f"{'ok' if row['placed'] else 'left unsorted: ' + row['reason']} |")
        overlay.write(out / f"overlay_{engine}.png", gray, objects, [row["pose"] for row in rows])
        report["engines"][engine] = {"seconds": seconds, "parts": rows}
    jsonio.write(out / "demo_results.json", report)
    print(f"image, truth, overlay_ENGINE.png and results in {out}/")
