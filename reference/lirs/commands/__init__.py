"""Subcommands of `lirs`; each module defines register(subparsers)."""

from ..errors import LirsError


def number_pair(text, option, meaning):
    """Two comma-separated numbers of a command-line option, e.g. --tilt 8,5."""
    try:
        a, b = (float(v) for v in text.split(","))
    except ValueError:
        raise LirsError(f"{option} takes {meaning}, not {text!r}") from None
    return a, b
