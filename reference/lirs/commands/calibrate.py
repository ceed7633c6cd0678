# SPDX-License-Identifier: Apache-2.0
"""`lirs calibrate`: REMC correction matrix from an image of a chessboard on the work plane."""

import numpy as np

from ..errors import LirsError
from ..imagefile import read_gray
from ..remc import calibrate, save_matrix


def register(sub):
    p = sub.add_parser("calibrate", help="REMC correction matrix from a chessboard image",
                       description="Find the chessboard's inner corners and fit the correction matrix A "
                                   "(paper eq. 26-27) that maps the image to a fronto-parallel view in pixel units.")
    p.add_argument("image", help="gray or colour image of a chessboard lying on the work plane")
    p.add_argument("--pattern", default="9x6", help="inner corners per row x per column (default 9x6)")
    p.add_argument("--out", default="remc.json", help="where to write the matrix (JSON)")
    p.set_defaults(func=run)


def parse_pattern(text):
    try:
        cols, rows = (int(n) for n in text.lower().split("x"))
    except ValueError:
        raise LirsError(f"--pattern must look like 9x6, not {text!r}") from None
    return cols, rows


def run(args):
    pattern = parse_pattern(args.pattern)
    a, info = calibrate(read_gray(args.image), pattern)
    save_matrix(args.out, a, info)
    with np.printoptions(precision=9, suppress=False):
        print(a)
    print(f"{info['corners']} corners, reprojection error rms {info['rms_px']:.4f} px, max {info['max_px']:.4f} px, "
          f"square {info['square_px']:.2f} px; wrote {args.out}")
    return 0
