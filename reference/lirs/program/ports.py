"""The ports of the post-frame engine: what IN reads and OUT writes, limb by limb.

Input ports: the frame descriptor the streaming stage hands over (desc.*) and the results of a
table_walk pass (walk.*). Output ports: the record buffer (rec.*, one address per 16-bit half-word of
the record, SPEC 6.2) and the parameters of a table_walk pass (walk.*). Every field has the width it has
at the largest parameter set; smaller cores pad with zeros. rtl/post/post_ports.vh is generated from
these tables (python -m lirs.program).
"""

from ..fixed.layout import FIELDS, RECORD_WORDS
from ..fixed.params import LARGEST, LINE_W, Params

P = Params(**LARGEST)

# (name, width in bits, signed), in address order from the space's base
DESC = [
    ("frame_id", 16, 0), ("flags", 16, 0), ("width", 16, 0), ("height", 16, 0), ("n_runs", P.RW, 0),
    ("xmin", P.XW, 0), ("xmax", P.XW, 0), ("ymin", P.YW, 0), ("ymax", P.YW, 0), ("n_lines", 4, 0),
    ("alpha", 24, 0), ("iter_limit", 8, 0), ("eq_thr", 17, 0), ("cs_thr", 17, 0), ("iso_thr", 17, 0),
    ("min_area", 32, 0), ("ref_angle", 24, 0),
    *[(f"m{p}{q}", P.MW(p, q), 0) for p, q in ((0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2), (3, 0), (2, 1),
                                               (1, 2), (0, 3))],
]
# sums of one pass: overlap, and per side (P: F > 0, Q: F < 0) the count, twice the x sum, the y sum
WALK_OUT = [("overlap", P.NW, 0), ("NP", P.NW, 0), ("XP2", P.MW(1, 0) + 1, 0), ("YP", P.MW(0, 1), 0),
            ("NQ", P.NW, 0), ("XQ2", P.MW(1, 0) + 1, 0), ("YQ", P.MW(0, 1), 0)]
# a pass's line from the first run's row y0 on: q0, r0 = divmod(K_y0, D), and the row step
# K_y+1 = K_y - (qc D + rc); the mirror centre (cx2, cy2) of the overlap
WALK_IN = [("D", P.D_W, 0), ("rc", P.D_W, 0), ("qc", LINE_W + 1, 1), ("q0", P.Q_W, 1), ("r0", P.D_W, 0),
           ("cx2", P.XW + 1, 0), ("cy2", P.YW + 1, 0)]

DESC_BASE, WALK_OUT_BASE = 0, 64
REC_BASE, WALK_IN_BASE = 0, 128


def limbs(width):
    return -(-width // 16)


def space(fields, base):
    """name -> (address, limbs, width, signed), consecutive from base."""
    out, addr = {}, base
    for name, width, signed in fields:
        out[name] = (addr, limbs(width), width, signed)
        addr += limbs(width)
    return out


def record_space():
    """Record fields as half-word addresses of the record buffer (every field starts at bit 0 or 16)."""
    out = {}
    for name, (word, lsb, width) in FIELDS.items():
        assert lsb % 16 == 0
        out[name] = (REC_BASE + 2 * word + lsb // 16, limbs(width), width, 0)
    return out


INPUTS = {"desc": space(DESC, DESC_BASE), "walk": space(WALK_OUT, WALK_OUT_BASE)}
OUTPUTS = {"rec": record_space(), "walk": space(WALK_IN, WALK_IN_BASE)}
DESC_LIMBS = sum(limbs(w) for _, w, _ in DESC)
WALK_OUT_LIMBS = sum(limbs(w) for _, w, _ in WALK_OUT)
WALK_IN_LIMBS = sum(limbs(w) for _, w, _ in WALK_IN)
REC_HALVES = 2 * RECORD_WORDS
assert DESC_BASE + DESC_LIMBS <= WALK_OUT_BASE and REC_BASE + REC_HALVES <= WALK_IN_BASE
