# SPDX-License-Identifier: Apache-2.0
"""JSON files and documents of the command line: one-line errors, and never NaN or Infinity (not JSON)."""

import json
from pathlib import Path

from .errors import LirsError


def dumps(obj, **kw):
    try:
        return json.dumps(obj, allow_nan=False, **kw)
    except ValueError:
        raise LirsError("a result is not a finite number and cannot be written as JSON") from None


def write(path, obj):
    """obj as an indented JSON file."""
    try:
        Path(path).write_text(dumps(obj, indent=1) + "\n")
    except OSError as exc:
        raise LirsError(f"cannot write {path}: {exc.strerror or exc}") from None


def load(path, what):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as exc:
        raise LirsError(f"cannot read {what} {path}: {exc.strerror or exc}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise LirsError(f"{what} {path} is not valid JSON: {exc}") from None
