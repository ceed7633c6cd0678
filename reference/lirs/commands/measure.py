# SPDX-License-Identifier: Apache-2.0
"""lirs measure: rotation angle of every part in one or more images.

An image that cannot be read or measured is reported on stderr and the others are measured; the exit
status is then 2. Otherwise it is 1 when an image has no part, else 0.
"""

import sys
from dataclasses import replace
from pathlib import Path

from .. import jsonio, overlay
from ..config import LirsConfig
from ..errors import LirsError, error_line
from ..imagefile import check_writable, read_image
from ..measure import MODES, check_levels, flag_mismatch, full_answer, measure_image, reference_object
from ..preprocess import PreprocessConfig
from ..remc import load_matrix
from . import number_pair

ENGINES = ("float", "fixed", "rtl", "hls")
# command-line option -> LirsConfig field
_CFG_OPTIONS = {"polarity": "polarity", "alpha": "alpha_deg", "iter_limit": "iter_limit", "eq_thr": "eq_thr",
                "cs_thr": "cs_thr", "iso_thr": "iso_thr", "min_area": "min_area"}


def add_settings_args(p):
    """Measurement settings shared by measure, sweep, sort and bench (checked by LirsConfig)."""
    g = p.add_argument_group("measurement settings")
    g.add_argument("--config", metavar="JSON", help="LirsConfig settings file (options below override it)")
    g.add_argument("--threshold", metavar="N|otsu", help="gray threshold 0..255, or otsu per frame")
    g.add_argument("--polarity", choices=["bright", "dark"], help="parts brighter or darker than background")
    g.add_argument("--alpha", type=float, metavar="DEG", help="deviation angle between separation lines, (0, 180)")
    g.add_argument("--iter-limit", type=int, metavar="N", help="separation lines tried, 1..255 (core: 1..N_LINES)")
    g.add_argument("--eq-thr", type=float, metavar="F", help="sides equal when |A1-A2| <= F*A, [0, 1]")
    g.add_argument("--cs-thr", type=float, metavar="F", help="centrosymmetric when self-overlap >= F, [0, 1]")
    g.add_argument("--iso-thr", type=float, metavar="F", help="isotropic when anisotropy <= F, [0, 1]")
    g.add_argument("--min-area", type=int, metavar="PX", help="smaller parts are flagged too_small, >= 0")
    g.add_argument("--denoise", choices=["none", "median", "gaussian"], default="none")
    g.add_argument("--open", type=int, default=0, metavar="PX", help="opening radius before labelling, 0..64")
    g.add_argument("--close", type=int, default=0, metavar="PX", help="closing radius before labelling, 0..64")
    g.add_argument("--min-blob", type=int, default=16, metavar="PX", help="ignore smaller components")


def add_engine_args(p):
    """Options that choose how a frame is measured (measure, sweep, sort)."""
    g = p.add_argument_group("engine")
    g.add_argument("--mode", choices=MODES, default="binary")
    g.add_argument("--engine", choices=ENGINES, default="float")
    g.add_argument("--remc", metavar="FILE", help="REMC correction matrix (JSON): the float engine, or a core "
                   "engine (fixed, rtl, hls) built with REMC")
    g.add_argument("--levels", metavar="LO,HI", help="background,part gray levels for sub-pixel weights")
    g.add_argument("--roi", action="store_true",
                   help="core engines: send each part's region as a frame of its own (images larger than the "
                        "core's frame, more parts than MAX_PARTS) instead of the image as one frame")


def settings(args):
    """(LirsConfig, PreprocessConfig) from the shared options."""
    d = jsonio.load(args.config, "configuration") if args.config else {}
    if not isinstance(d, dict):
        raise LirsError("a configuration file must hold a JSON object")
    for opt, name in _CFG_OPTIONS.items():
        if getattr(args, opt) is not None:
            d[name] = getattr(args, opt)
    threshold = None
    if args.threshold is not None:
        if args.threshold == "otsu":
            threshold = "otsu"
        else:
            try:
                d["threshold"] = int(args.threshold)
            except ValueError:
                raise LirsError(f"--threshold takes a number 0..255 or otsu, not {args.threshold!r}") from None
    try:
        cfg = LirsConfig.from_dict(d)
    except TypeError as exc:
        raise LirsError(f"bad configuration: {exc}") from None
    pre = PreprocessConfig(denoise=args.denoise, threshold=threshold, open_px=args.open,
                           close_px=args.close, min_blob=args.min_blob)
    return cfg, pre


def measurer(args, cfg, pre):
    """callable(gray, cfg) -> objects for the chosen engine, once the engine's limits accept cfg."""
    remc = load_matrix(args.remc) if args.remc else None
    if args.engine == "float":
        levels = number_pair(args.levels, "--levels", "LO,HI (two gray levels)") if args.levels else None
        if levels:
            check_levels(levels)
        if args.roi:
            raise LirsError("--roi chooses how a core engine sees the image; the float engine measures it whole")
        return lambda gray, cfg: measure_image(gray, cfg, args.mode, remc, pre, levels=levels)
    if args.mode != "binary" or args.levels:
        raise LirsError(f"--mode subpixel and --levels need --engine float, not {args.engine}")
    from .. import engines               # the fixed-point model and the core simulations load on demand
    engines.check_core(cfg, engines.core_params(args.engine, None, remc))
    return lambda gray, cfg: engines.measure_image(gray, cfg, args.engine, pre, roi=args.roi, remc=remc)


def _fmt(v, width):
    return f"{'-':>{width}}" if v is None else f"{v:{width}.3f}"


def table(doc):
    found = f"{len(doc['objects'])} part(s)" if doc["objects"] else "no part found (empty)"
    lines = [f"{doc['image']} ({doc['width']}x{doc['height']}, {doc['bit_depth']}-bit), engine {doc['engine']}, "
             f"mode {doc['mode']}: {found}"]
    if doc["objects"]:
        lines.append(f"{'#':>3} {'bbox':<22} {'area':>10} {'centroid x':>11} {'y':>9} {'axis':>8} "
                     f"{'direction':>9} {'rotation':>9}  status")
    for i, o in enumerate(doc["objects"]):
        c = o["centroid"] or (None, None)
        lines.append(f"{i:>3} {','.join(map(str, o['bbox'])):<22} {o['area']:>10.1f} {_fmt(c[0], 11)} "
                     f"{_fmt(c[1], 9)} {_fmt(o['axis_deg'], 8)} {_fmt(o['direction_deg'], 9)} "
                     f"{_fmt(o['rotation_deg'], 9)}  {'ok' if full_answer(o) else ' '.join(o['status'])}")
    return "\n".join(lines)


def overlay_path(out, index, count):
    """OUT itself for one image; OUT's stem numbered by the image's place in the list for several."""
    out = Path(out)
    return out if count == 1 else out.with_name(f"{out.stem}-{index}{out.suffix}")


def run(args):
    cfg, pre = settings(args)
    measure = measurer(args, cfg, pre)
    if args.overlay:
        check_writable(args.overlay)
    ref = None
    if args.reference:
        ref = reference_object(measure(read_image(args.reference, args.bit_depth)[0], cfg))
        cfg = replace(cfg, ref_angle_deg=ref["direction_deg"])
    elif args.ref_angle is not None:
        cfg = replace(cfg, ref_angle_deg=args.ref_angle)
    failed = empty = 0
    for i, path in enumerate(args.images):
        try:
            gray, depth = read_image(path, args.bit_depth)
            objs = measure(gray, cfg)
            if ref is not None:
                flag_mismatch(objs, ref)
            doc = {"image": path, "width": int(gray.shape[1]), "height": int(gray.shape[0]), "bit_depth": depth,
                   "engine": args.engine, "mode": args.mode, "status": [] if objs else ["empty"], "objects": objs}
            print(jsonio.dumps(doc) if args.json else table(doc), flush=True)
            if args.overlay:
                overlay.write(overlay_path(args.overlay, i, len(args.images)), gray, objs)
        except LirsError as exc:
            print(error_line(args.command, exc), file=sys.stderr, flush=True)
            failed += 1
            continue
        empty += not objs
    return 2 if failed else 1 if empty else 0


def register(sub):
    p = sub.add_parser("measure", help="measure the rotation angle of the parts in images",
                       description=__doc__)
    p.add_argument("images", nargs="+", metavar="IMAGE")
    ref = p.add_mutually_exclusive_group()
    ref.add_argument("--reference", metavar="IMG",
                     help="image whose largest whole part defines rotation 0 and the shape every part must match")
    ref.add_argument("--ref-angle", type=float, metavar="DEG", help="direction of the reference pose")
    p.add_argument("--json", action="store_true", help="one JSON document per image")
    p.add_argument("--overlay", metavar="OUT.png",
                   help="write the image with every part annotated (several images: OUT-0.png, OUT-1.png, ...)")
    p.add_argument("--bit-depth", type=int, choices=range(8, 17), metavar="8..16",
                   help="bits of data in 16-bit images (default: 10, 12, 14 or 16, the fewest that hold the "
                        "largest value)")
    add_settings_args(p)
    add_engine_args(p)
    p.set_defaults(func=run)
