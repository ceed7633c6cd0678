"""Measurement settings shared by every engine (float units; the core's registers derive from them)."""

from dataclasses import asdict, dataclass, fields

from .errors import LirsError


@dataclass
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
        if not 0 <= self.threshold <= 255:
            raise LirsError(f"threshold {self.threshold} is outside 0..255")
        if self.iter_limit < 1:
            raise LirsError("iter_limit must be at least 1")
        for name in ("eq_thr", "cs_thr", "iso_thr"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise LirsError(f"{name} must lie in [0, 1]")

    def to_dict(self):
        return asdict(self)

    @classmethod
    def from_dict(cls, d):
        known = {f.name for f in fields(cls)}
        unknown = set(d) - known
        if unknown:
            raise LirsError(f"unknown configuration keys: {', '.join(sorted(unknown))}")
        return cls(**d)
