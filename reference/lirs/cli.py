"""The `lirs` command line: one subcommand per module in lirs.commands."""

import argparse
import importlib
import sys

from .errors import LirsError

COMMANDS = ["render", "measure", "sweep", "calibrate", "pose_error", "sort", "bench", "vectors", "board", "demo"]


def build_parser():
    parser = argparse.ArgumentParser(prog="lirs", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    for name in COMMANDS:
        importlib.import_module(f".commands.{name}", __package__).register(sub)
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        return args.func(args) or 0
    except LirsError as exc:
        print(f"lirs {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:              # output piped into e.g. head, which stopped reading
        sys.stderr.close()
        return 141


if __name__ == "__main__":
    sys.exit(main())
