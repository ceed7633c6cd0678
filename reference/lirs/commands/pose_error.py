# SPDX-License-Identifier: Apache-2.0
"""`lirs pose-error`: the camera-pose error model (paper Fig. 12, Fig. 13) and a Table-1 REMC experiment."""

import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

from .. import pose_error as pe  # noqa: E402
from ..config import LirsConfig  # noqa: E402
from . import finite  # noqa: E402


def register(sub):
    p = sub.add_parser("pose-error", help="rotation-angle error of a tilted camera, with and without REMC",
                       description="Simulate the paper's section 4: direction error of work-plane vectors seen "
                                   "through tilted cameras (Fig. 12, Fig. 13) and the plate measured through a "
                                   "tilted camera without and with the REMC correction (Table 1).")
    p.add_argument("--out", required=True, help="output directory for the PNG plots and CSV/markdown tables")
    p.add_argument("--alpha", type=finite, default=pe.TABLE1_TILT[0], help="camera tilt about X for Fig. 12 "
                                                                          "and Table 1 (degrees)")
    p.add_argument("--beta", type=finite, default=pe.TABLE1_TILT[1], help="camera tilt about Y (degrees)")
    p.add_argument("--size", type=finite, default=60.0, help="plate length in mm (0.1 mm/px camera)")
    p.add_argument("--mode", choices=("binary", "subpixel"), default="binary")
    p.add_argument("--engine", choices=("float", "fixed", "rtl", "hls"), default="float",
                   help="who measures Table 1 (a core engine measures it through its REMC build)")
    p.add_argument("--noise", type=finite, default=0.0, help="Gaussian noise sigma of the rendered images")
    p.add_argument("--blur", type=finite, default=0.7, help="Gaussian blur sigma of the rendered images (px)")
    p.set_defaults(func=run)


def _plot(path, curves, xlabel, title):
    fig, ax = plt.subplots(figsize=(7, 3.6))
    for label, (x, y) in curves.items():
        ax.plot(x, y, lw=1.2, label=label)
    ax.axhline(0.0, color="gray", lw=0.5)
    ax.set(xlabel=xlabel, ylabel="measured - true direction (deg)", title=title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def run(args):
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    pose = pe.tilted_camera(args.alpha, args.beta)
    tilt = f"alpha {args.alpha:g}, beta {args.beta:g} deg"

    xs = np.linspace(-80.0, 80.0, 161)
    f12 = pe.fig12(pose, xs)
    _write_csv(out / "fig12.csv", ["x_mm"] + [f"error_{a:g}deg" for a in f12],
               [[x] + [f12[a][i] for a in f12] for i, x in enumerate(xs)])
    _plot(out / "fig12.png", {f"vector at {a:g} deg": (xs, e) for a, e in f12.items()},
          "start point x on the line y = 50 mm (mm)", f"Fig. 12: vectors moving along y = 50 mm ({tilt})")

    angles = np.arange(360.0)
    f13 = pe.fig13(angles=angles)
    _write_csv(out / "fig13.csv", ["angle_deg"] + [f"error_a{a:g}_b{b:g}" for a, b in f13],
               [[t] + [f13[k][i] for k in f13] for i, t in enumerate(angles)])
    _plot(out / "fig13.png", {f"alpha {a:g}, beta {b:g}": (angles, e) for (a, b), e in f13.items()},
          "true direction (deg)", "Fig. 13: vector turning about the aimed point")

    rows, info = pe.table1(pose, size_mm=args.size, cfg=LirsConfig(), mode=args.mode, noise_sigma=args.noise,
                           blur_sigma=args.blur, engine=args.engine)
    keys = ["ideal", "measured", "corrected", "error", "corrected_error"]
    _write_csv(out / "table1.csv", keys, [[r[k] for k in keys] for r in rows])
    lines = [f"Plate ({args.size:g} mm) through a camera tilted by {tilt}, {args.mode} mode, engine {args.engine}; REMC calibrated "
             f"from a 9x6 chessboard (reprojection rms {info['rms_px']:.4f} px).", "",
             "| ideal (deg) | measured (deg) | corrected (deg) | error (deg) | corrected error (deg) |",
             "|---:|---:|---:|---:|---:|"]
    lines += [f"| {r['ideal']:.0f} | {r['measured']:.3f} | {r['corrected']:.3f} | {r['error']:+.3f} | "
              f"{r['corrected_error']:+.3f} |" for r in rows]
    (out / "table1.md").write_text("\n".join(lines) + "\n")

    print("\n".join(lines))
    print(f"\nFig. 12 ({tilt}): max |error| " + ", ".join(f"{a:g} deg: {np.abs(e).max():.3f}" for a, e in f12.items()))
    print("Fig. 13: max |error| " + ", ".join(f"({a:g}, {b:g}): {np.abs(e).max():.3f}" for (a, b), e in f13.items()))
    print(f"Table 1: max |error| {max(abs(r['error']) for r in rows):.3f} deg uncorrected, "
          f"{max(abs(r['corrected_error']) for r in rows):.3f} deg with REMC; wrote {out}/")
    return 0
