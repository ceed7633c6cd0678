# SPDX-License-Identifier: Apache-2.0
"""lirs vectors: write the golden vector suite for the C++ benches (format: lirs/fixed/vectors.py)."""

from ..fixed.cases import suite
from ..fixed.params import Params
from ..fixed.vectors import write_case
from ..scene import SEED


def register(sub):
    p = sub.add_parser("vectors", help="write golden vector files (input beats, registers, expected records)")
    p.add_argument("outdir", help="folder for NAME.vec / NAME.beats pairs")
    p.add_argument("--suite", choices=("quick", "full", "remc"), default="quick",
                   help="quick: a few frames per case (make test); full: the long suite; remc: the REMC suite, "
                        "for a core built with REMC = 1")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--only", help="write only the cases whose name contains this text")
    p.set_defaults(func=run)


def run(args):
    SEED.check("seed", args.seed)
    params = Params(REMC=int(args.suite == "remc"))
    total = 0
    for name, events in suite(args.suite, args.seed, params).items():
        if args.only and args.only not in name:
            continue
        total += len(write_case(args.outdir, name, events, params))
    print(f"{total} records written to {args.outdir}")
