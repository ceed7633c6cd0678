# SPDX-License-Identifier: Apache-2.0
"""The ports of the post-frame engine: what IN reads and OUT writes, limb by limb.

Input ports: the frame descriptor (desc.*): the fields the streaming stage hands over, from DESC_BASE,
and the registers latched at the frame's SOF, which post_frame reads from the frame's page in lirs_regs
(PAGE_BASE + 2 x the register's word address + the half); part_label's counts (part.*), from PART_BASE. A part's moments, box,
run count and cut flag are no ports: take_part writes them into the listing's variables PART_VARS.
Output ports: the record buffer (rec.*, one address per 16-bit half-word of the record, SPEC 6.2). Every
field has the width it has at the largest parameter set; smaller cores pad with zeros. table_walk reads
and writes its variables in the register file itself (WALK_VARS). rtl/post/post_ports.vh is generated from
these tables (python -m lirs.program).
"""

from ..fixed.layout import FIELDS, OPTIONAL, RECORD_WORDS, REGS
from ..fixed.params import LARGEST, Params

P = Params(**LARGEST)

# (name, width in bits, signed), in address order from the space's base
DESC = [("frame_id", 16, 0), ("flags", 16, 0), ("width", 16, 0), ("height", 16, 0), ("n_lines", 4, 0),
        ("cent_w", 5, 0)]
PART = [("parts", 8, 0), ("specks", 16, 0), ("parts_dropped", 16, 0)]
# the moments of a part, and the variables take_part loads them into (m20 and m21 times 6: table_walk
# sums them without division), with its box, runs and cut flag
MOMENTS = ("m00", "m10", "m01", "m20", "m11", "m02", "m30", "m21", "m12", "m03")
PART_VARS = ("N", "m10", "m01", "m20x6", "m11", "m02", "m30", "m21x6", "m12", "m03",
             "xmin", "xmax", "ymin", "ymax", "n_runs", "cut")
SIX = {"m20x6": "m20", "m21x6": "m21"}
# the listing's variables table_walk uses, in the register file (post_frame_prog.vh gives their addresses)
WALK_VARS = ("walk_q", "walk_r", "walk_d", "walk_rc", "walk_qc", "walk_cx2", "walk_cy2",
             "NP", "XP2", "YP", "NZ", "XZ", "YZ", "overlap")
# take_run's variables (programs built with REMC)
RUN_VARS = ("run_y", "run_xa", "run_xb", "run_more")

# the registers of a page: the rw registers after FRAME_H, as lirs_regs copies them (ALPHA .. MIN_BLOB),
# then those of the options a core is built with (the REMC matrix)
_RW = [name for name, (_, access, _, _) in REGS.items() if access == "rw" and name not in OPTIONAL]
PAGED = tuple(_RW[_RW.index("FRAME_H") + 1:])
OPTIONAL_PAGED = tuple(name for name, (_, access, _, _) in REGS.items() if access == "rw" and name in OPTIONAL)

DESC_BASE, PART_BASE, PAGE_BASE, REC_BASE = 0, 8, 64, 0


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


def page_space():
    """Paged registers as input ports: a page holds 32 words of two halves."""
    out = {}
    for name in PAGED + OPTIONAL_PAGED:
        offset, _, _, width = REGS[name]
        assert offset >> 2 < 32 and limbs(width) <= 2
        out[name.lower()] = (PAGE_BASE + 2 * (offset >> 2), limbs(width), width, 0)
    return out


INPUTS = {"desc": {**space(DESC, DESC_BASE), **page_space()}, "part": space(PART, PART_BASE)}
# post_frame decodes 16 limbs (the descriptor's, then part_label's) and the page at address bits AW-1:6
assert sum(limbs(w) for _, w, _ in DESC) <= PART_BASE and PART_BASE + sum(limbs(w) for _, w, _ in PART) <= 16
assert PAGE_BASE % 64 == 0
OUTPUTS = {"rec": record_space()}
DESC_LIMBS = sum(limbs(w) for _, w, _ in DESC)
REC_HALVES = 2 * RECORD_WORDS
