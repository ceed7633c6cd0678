# SPDX-License-Identifier: Apache-2.0
"""lirs bench: time per 1628x1236 single-part frame, float LIRS beside an OpenCV-only baseline; with
--hardware also the RTL core's table (lirs.hwbench: clock cycles from the Verilator harness, frames per
second at the Fmax of build/synth/summary.json)."""

import platform

from .. import hwbench, jsonio
from ..bench import bench_frame, default_rows, engine_rows, markdown, time_rows
from ..errors import LirsError
from ..shapes import SHAPE_NAMES
from . import finite
from .measure import add_settings_args, settings


def run(args):
    if args.repeats < 1:
        raise LirsError("--repeats must be at least 1")
    cfg, pre = settings(args)
    gray = bench_frame(args.shape, args.size, args.width, args.height, args.angle)
    rows = default_rows(cfg, pre)
    if args.engines:
        rows += engine_rows([e for e in args.engines.split(",") if e], cfg, pre)
    results = time_rows(rows, gray, args.repeats)
    desc = f"{args.width}x{args.height}, one {args.shape} of {args.size:g} px at {args.angle:g} deg"
    print(markdown(results, desc))
    hardware = hwbench.rows() if args.hardware else None
    if hardware:
        print("\n" + hwbench.markdown(hardware))
    if args.json:
        doc = dict(frame=desc, machine=platform.processor() or platform.machine(), python=platform.python_version(),
                   config=cfg.to_dict(), results=results, hardware=hardware)
        jsonio.write(args.json, doc)
    return 0


def register(sub):
    p = sub.add_parser("bench", help="time the measurement per frame", description=__doc__)
    p.add_argument("--repeats", type=int, default=30)
    p.add_argument("--shape", default="plate", choices=SHAPE_NAMES)
    p.add_argument("--size", type=finite, default=420.0, metavar="PX")
    p.add_argument("--angle", type=finite, default=37.0, metavar="DEG")
    p.add_argument("--width", type=int, default=1628)
    p.add_argument("--height", type=int, default=1236)
    p.add_argument("--engines", metavar="LIST", help="also time these lirs.engines engines, e.g. fixed,rtl")
    p.add_argument("--json", metavar="FILE", help="write the results as JSON")
    p.add_argument("--hardware", action="store_true",
                   help="add the RTL core's cycles, latency and Fmax-derived frame rate (lirs.hwbench)")
    add_settings_args(p)
    p.set_defaults(func=run)
