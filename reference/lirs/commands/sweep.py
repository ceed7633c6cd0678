# SPDX-License-Identifier: Apache-2.0
"""lirs sweep: the rotary-stage experiment of the paper (section 3.3) on rendered frames."""

import csv
from pathlib import Path

from .. import jsonio, plots
from ..errors import LirsError
from ..scene import render
from ..shapes import SHAPE_NAMES
from ..sweep import Progress, SweepSpec, main_object, run as run_sweep, summary
from . import finite, number_pair
from .measure import add_engine_args, add_settings_args, measurer, settings


def write_outputs(out, rows, summ, ref, last):
    try:
        out.mkdir(parents=True, exist_ok=True)
        with open(out / "sweep.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=["angle", "truth", "measured", "error", "time_ms", "flags"])
            w.writeheader()
            w.writerows(rows)
        jsonio.write(out / "summary.json", summ)
        plots.plot_error(rows, out / "error.png", f"{summ['spec']['shape']}: measured - true rotation")
        plots.plot_time(rows, out / "time.png")
        panels = [(ref["gray"], ref["obj"], f"reference, {ref['angle']:g} deg")]
        if last is not None:
            panels.append(last)
        plots.plot_overlay(panels, out / "overlay.png", ref_deg=ref["obj"]["direction_deg"])
    except OSError as exc:
        raise LirsError(f"cannot write the sweep results to {out}: {exc.strerror or exc}") from None


def _f(v):
    return "-" if v is None else f"{v:.4f}"


def run(args):
    cfg, pre = settings(args)
    measure = measurer(args, cfg, pre)
    spec = SweepSpec(shape=args.shape, size=args.size, width=args.width, height=args.height, start=args.start,
                     stop=args.stop, step=args.step, noise=args.noise, blur=args.blur, seed=args.seed,
                     tilt=number_pair(args.tilt, "--tilt", "ALPHA,BETA in degrees") if args.tilt else None)
    angles = spec.angles()
    rows, ref = run_sweep(spec, lambda gray: measure(gray, cfg), Progress(len(angles), "sweep"))
    summ = summary(rows, spec)
    summ.update(engine=args.engine, mode=args.mode, remc=args.remc, config=cfg.to_dict())
    if args.out:
        # Fig. 4 pairs the reference with the pose half a turn away: same axis, opposite direction.
        half = min(angles, key=lambda a: abs(a - (angles[0] + 180.0)))
        gray, _ = render(spec.scene(half))
        obj = main_object(measure(gray, cfg))
        write_outputs(Path(args.out), rows, summ, ref, (gray, obj, f"{half:g} deg") if obj else None)
    print(f"{spec.shape} {spec.size:g} px, {summ['frames']} frames {spec.start:g}..{spec.stop:g} step {spec.step:g}, "
          f"engine {args.engine}, mode {args.mode}: measured {summ['measured']}, flagged {summ['flagged']}")
    print(f"abs error (deg): max {_f(summ['max_abs_error_deg'])}  mean {_f(summ['mean_abs_error_deg'])}  "
          f"rms {_f(summ['rms_error_deg'])};  time per frame: median {summ['median_time_ms']:.2f} ms")
    if args.out:
        print(f"wrote {args.out}/sweep.csv, summary.json, error.png, time.png, overlay.png")
    return 0


def register(sub):
    p = sub.add_parser("sweep", help="rotate a rendered part step by step and measure every frame",
                       description=__doc__)
    p.add_argument("--shape", default="plate", choices=SHAPE_NAMES)
    p.add_argument("--size", type=finite, default=420.0, metavar="PX", help="longest extent of the part")
    p.add_argument("--width", type=int, default=1628)
    p.add_argument("--height", type=int, default=1236)
    p.add_argument("--start", type=finite, default=1.0, metavar="DEG")
    p.add_argument("--stop", type=finite, default=360.0, metavar="DEG")
    p.add_argument("--step", type=finite, default=1.0, metavar="DEG")
    p.add_argument("--noise", type=finite, default=0.0, metavar="SIGMA", help="gray noise (levels)")
    p.add_argument("--blur", type=finite, default=0.0, metavar="SIGMA", help="Gaussian blur (pixels)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--tilt", metavar="ALPHA,BETA", help="camera tilt in degrees (paper section 4)")
    p.add_argument("--out", metavar="DIR", help="write sweep.csv, summary.json and the plots here")
    add_settings_args(p)
    add_engine_args(p)
    p.set_defaults(func=run)
