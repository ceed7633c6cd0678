# SPDX-License-Identifier: Apache-2.0
"""Compile rtl/post/post_frame.lst into the post-frame engine's ROM and register-file images.

    python -m lirs.program [--check] [--dump [--remc 1]]

writes rtl/post/post_frame_prog.vh and post_frame_remc_prog.vh (the program of the default and of the
REMC build, and their constants, as Verilog parameters for post_seq) and rtl/post/post_ports.vh (the port
addresses, for post_frame); --check only reports whether they are up to date (exit 1 if not), --dump
prints a build's program with its listing lines.
"""

import argparse
import sys

from . import build
from .isa import word_w


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="only check that the outputs are up to date")
    ap.add_argument("--dump", action="store_true", help="print the program")
    ap.add_argument("--remc", type=int, choices=(0, 1), default=0, help="the build --dump prints (REMC 0 or 1)")
    args = ap.parse_args(argv)
    prog = build.program(args.remc)
    if args.dump:
        for i, ins in enumerate(prog.instrs):
            print(f"{i:4d}  {ins.encode(prog.addr_w):0{(word_w(prog.addr_w) + 3) // 4}x}  {ins.op:6s} d={ins.d} a={ins.a} b={ins.b} "
                  f"n={ins.n} na={ins.na} nb={ins.nb}  {ins.note}")
    stale = []
    for path, text in build.outputs().items():
        if not path.exists() or path.read_text() != text:
            stale.append(path)
            if not args.check:
                path.write_text(text)
    if args.check and stale:
        print("out of date: " + ", ".join(p.name for p in stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
