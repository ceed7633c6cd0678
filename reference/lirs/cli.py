# SPDX-License-Identifier: Apache-2.0
"""The `lirs` command line: one subcommand per module in lirs.commands."""

import argparse
import importlib
import sys

from .errors import LirsError, error_line

COMMANDS = ["render", "measure", "sweep", "calibrate", "pose_error", "sort", "bench", "vectors", "board", "demo"]


class Parser(argparse.ArgumentParser):
    """argparse with its errors in one line, like every other error of the command line."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser():
    parser = Parser(prog="lirs", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    for name in COMMANDS:
        importlib.import_module(f".commands.{name}", __package__).register(sub)
    return parser, sub.choices


def main(argv=None):
    parser, commands = build_parser()
    args, extra = parser.parse_known_args(argv)
    if extra:                            # reported by the subcommand, which knows its options
        commands[args.command].error(f"unrecognized arguments: {' '.join(extra)}")
    try:
        return args.func(args) or 0
    except LirsError as exc:
        print(error_line(args.command, exc), file=sys.stderr)
        return 2
    except BrokenPipeError:              # output piped into e.g. head, which stopped reading
        sys.stderr.close()
        return 141
    except OSError as exc:               # a file or folder the command could not create, read or write
        print(error_line(args.command, f"cannot use {exc.filename or 'a file'}: {exc.strerror or exc}"),
              file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
