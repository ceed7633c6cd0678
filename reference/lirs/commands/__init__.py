# SPDX-License-Identifier: Apache-2.0
"""Subcommands of `lirs`; each module defines register(subparsers)."""

import argparse
import math

from ..errors import LirsError


def finite(text):
    """argparse type of a number option: a finite number."""
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"not a finite number: {text!r}")
    return v


def number_pair(text, option, meaning):
    """Two comma-separated finite numbers of a command-line option, e.g. --tilt 8,5."""
    try:
        a, b = (finite(v) for v in text.split(","))
    except (ValueError, argparse.ArgumentTypeError):
        raise LirsError(f"{option} takes {meaning}, not {text!r}") from None
    return a, b
