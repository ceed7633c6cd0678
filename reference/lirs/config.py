# SPDX-License-Identifier: Apache-2.0
"""Measurement settings shared by every engine, and the one place where settings are checked.

Every engine accepts the same settings in the same ranges: the ranges the core's registers impose
(lirs.fixed.layout) hold for the float engine too, so that no engine answers a setting that another one
would wrap or clamp. What only the core cannot do is refused by lirs.engines.check_core.
"""

import math
import numbers
from dataclasses import asdict, dataclass, fields

from .errors import LirsError
from .fixed.layout import REGS


@dataclass(frozen=True)
class Range:
    """The accepted values of one numeric setting: an integer or a finite number in [lo, hi] (or (lo, hi))."""
    integer: bool
    lo: float = -math.inf
    hi: float = math.inf
    open: bool = False
    limit: str = ""           # what sets the range, named in the message

    def check(self, name, v):
        if self.integer:
            ok = isinstance(v, numbers.Integral) and not isinstance(v, bool) and self.lo <= v <= self.hi
            want = f"an integer in {self.lo}..{self.hi}" if self.hi < math.inf else f"an integer >= {self.lo}"
        else:
            ok = (isinstance(v, numbers.Real) and not isinstance(v, bool) and math.isfinite(v)
                  and (self.lo < v < self.hi if self.open else self.lo <= v <= self.hi))
            ends = f"({self.lo:g}, {self.hi:g})" if self.open else f"[{self.lo:g}, {self.hi:g}]"
            want = ("a finite number" if self.lo == -math.inf else
                    f"a finite number >= {self.lo:g}" if self.hi == math.inf else f"a number in {ends}")
        if not ok:
            raise LirsError(f"{name} must be {want}{f' ({self.limit})' if self.limit else ''}, not {v!r}")


def register_range(name, lo):
    """Integers from lo up to the largest value of a core register (SPEC.md 6.1)."""
    width = REGS[name][3]
    return Range(True, lo, (1 << width) - 1, limit=f"the core's {width}-bit {name} register")


def check_fields(obj, ranges):
    """Check every field of a settings dataclass that has a Range."""
    for name, rng in ranges.items():
        rng.check(name, getattr(obj, name))


RANGES = {
    "threshold": register_range("THRESHOLD", 0),
    "alpha_deg": Range(False, 0.0, 180.0, open=True),      # lines repeat every 180 degrees
    "iter_limit": register_range("ITER_LIMIT", 1),
    "eq_thr": Range(False, 0.0, 1.0),
    "cs_thr": Range(False, 0.0, 1.0),
    "iso_thr": Range(False, 0.0, 1.0),
    "min_area": register_range("MIN_AREA", 0),
    "ref_angle_deg": Range(False),
}


@dataclass(frozen=True)
class LirsConfig:
    threshold: int = 128          # gray level; part pixel when g >= threshold (polarity "bright")
    polarity: str = "bright"      # "bright": part brighter than background, "dark": darker
    alpha_deg: float = 90.0       # deviation angle between successive separation lines
    iter_limit: int = 2           # separation lines tried: theta + n*alpha, n = 1..iter_limit
    eq_thr: float = 0.01          # sides count as equal when |A1 - A2| <= eq_thr * A
    cs_thr: float = 0.95          # centrosymmetric when 180-degree self-overlap >= cs_thr * A
    iso_thr: float = 0.05         # isotropic inertia when |l1 - l2| / (l1 + l2) <= iso_thr
    min_area: int = 2000          # smaller parts are flagged too_small
    ref_angle_deg: float = 0.0    # direction of the reference pose

    def __post_init__(self):
        if self.polarity not in ("bright", "dark"):
            raise LirsError(f"polarity must be 'bright' or 'dark', not {self.polarity!r}")
        check_fields(self, RANGES)

    def to_dict(self):
        return asdict(self)

    @classmethod
    def from_dict(cls, d):
        if not isinstance(d, dict):
            raise LirsError("a configuration must be a JSON object")
        known = {f.name for f in fields(cls)}
        unknown = set(d) - known
        if unknown:
            raise LirsError(f"unknown configuration keys: {', '.join(sorted(unknown))}")
        return cls(**d)
