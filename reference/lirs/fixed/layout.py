# SPDX-License-Identifier: Apache-2.0
"""Generated from reference/lirs/fixed/layout.toml by lirs.fixed.gen_layout; do not edit."""

VERSION = 3
RECORD_WORDS = 36

# flag name -> bit of the record's flags field
FLAGS = {
    "empty": 0,  # the frame keeps no part: its one record has every derived field 0
    "too_small": 1,  # part area below MIN_AREA
    "border": 2,  # bounding box touches the frame edge
    "centrosymmetric": 3,  # 180-degree self-overlap >= CS_THR: direction is the axis only (ambiguous by 180 degrees)
    "isotropic": 4,  # inertia isotropic within ISO_THR: the axis is ill-conditioned
    "no_split": 5,  # no candidate line gave sides differing by more than EQ_THR: direction is the axis only
    "table_full": 6,  # the part reaches the line where the line table overflowed, so it may have lost pixels: overlap and split not evaluated, direction is the axis only
    "bad_line": 7,  # a line shorter or longer than the first line of the frame
    "no_sof": 8,  # beats outside any frame were dropped since the previous record
    "oversize": 9,  # frame wider than MAX_W or taller than MAX_H: the excess was dropped
    "truncated": 10,  # start of frame arrived before FRAME_H lines were complete
    "parts_full": 11,  # the frame held more than MAX_PARTS parts: the later ones were dropped (parts_dropped)
    "runs_full": 12,  # the frame had more than MAX_RUNS runs: the parts after the line table's last run are not seen
    "remc_range": 13,  # REMC on, but the part lies where the correction leaves its range (w < 1/4, or |e| > 1/8 across the part): the part is measured uncorrected
}

# register name -> (byte offset, access, reset value, width in bits)
REGS = {
    "CTRL": (0x00, "rw", 0x0, 1),  # bit 0 POLARITY: 0 part = (g >= THRESHOLD), 1 part = (g < THRESHOLD)
    "THRESHOLD": (0x04, "rw", 0x80, 8),  # binarisation threshold
    "FRAME_H": (0x08, "rw", 0x0, 16),  # lines per frame; 0: a frame ends at the next start of frame
    "ALPHA": (0x0C, "rw", 0x400000, 24),  # deviation angle between candidate lines, binary angle (2^24 per turn)
    "ITER_LIMIT": (0x10, "rw", 0x2, 8),  # candidate lines tried, clamped to 1..N_LINES
    "EQ_THR": (0x14, "rw", 0x28F, 17),  # sides unequal when |NP - NQ| * 2^16 > EQ_THR * N
    "CS_THR": (0x18, "rw", 0xF333, 17),  # centrosymmetric when overlap * 2^16 >= CS_THR * N
    "ISO_THR": (0x1C, "rw", 0xCCD, 17),  # isotropic when anisotropy * 2^16 <= ISO_THR (see SPEC.md, axis_angle)
    "MIN_AREA": (0x20, "rw", 0x7D0, 32),  # too_small when N < MIN_AREA
    "REF_ANGLE": (0x24, "rw", 0x0, 24),  # direction of the reference pose, binary angle
    "MIN_BLOB": (0x28, "rw", 0x10, 16),  # parts of fewer pixels are specks: dropped and counted
    "ID": (0x40, "ro", 0x4C495253, 32),  # reads 'LIRS'
    "CONFIG": (0x44, "ro", 0x0, 32),  # [3:0] XW, [7:4] YW, [12:8] RW, [19:16] N_LINES, [31:24] layout version
    "FRAMES": (0x48, "ro", 0x0, 32),  # records emitted since reset
    "DROPPED": (0x4C, "ro", 0x0, 32),  # beats dropped outside any frame since reset
    "STATUS": (0x50, "ro", 0x0, 2),  # bit 0 a frame is streaming, bit 1 the post-frame engine is busy
    "CAPACITY": (0x54, "ro", 0x0, 32),  # [7:0] MAX_PARTS, [8] REMC, [31:16] MAX_RUNS
    "REMC_A11": (0x60, "rw", 0x10000000, 32),  # REMC coefficient a11, signed, in units of 2^-28
    "REMC_A12": (0x64, "rw", 0x0, 32),  # REMC coefficient a12, signed, in units of 2^-28
    "REMC_A13": (0x68, "rw", 0x0, 32),  # REMC coefficient a13, signed, in units of 2^-12 pixel
    "REMC_A21": (0x6C, "rw", 0x0, 32),  # REMC coefficient a21, signed, in units of 2^-28
    "REMC_A22": (0x70, "rw", 0x10000000, 32),  # REMC coefficient a22, signed, in units of 2^-28
    "REMC_A23": (0x74, "rw", 0x0, 32),  # REMC coefficient a23, signed, in units of 2^-12 pixel
    "REMC_A31": (0x78, "rw", 0x0, 32),  # REMC coefficient a31, signed, in units of 2^-40 per pixel
    "REMC_A32": (0x7C, "rw", 0x0, 32),  # REMC coefficient a32, signed, in units of 2^-40 per pixel
}

# registers of an optional part of the core: name -> the build option (Params) that has them
OPTIONAL = {
    "REMC_A11": "remc",
    "REMC_A12": "remc",
    "REMC_A13": "remc",
    "REMC_A21": "remc",
    "REMC_A22": "remc",
    "REMC_A23": "remc",
    "REMC_A31": "remc",
    "REMC_A32": "remc",
}

# record field name -> (word, lsb, width in bits); wide fields span words, LS word first
FIELDS = {
    "flags": (0, 0, 16),
    "frame_id": (0, 16, 16),
    "width": (1, 0, 16),
    "height": (1, 16, 16),
    "n_used": (2, 0, 8),
    "n_runs": (2, 16, 16),
    "m00": (3, 0, 64),
    "m10": (5, 0, 64),
    "m01": (7, 0, 64),
    "m20": (9, 0, 64),
    "m11": (11, 0, 64),
    "m02": (13, 0, 64),
    "m30": (15, 0, 64),
    "m21": (17, 0, 64),
    "m12": (19, 0, 64),
    "m03": (21, 0, 64),
    "xmin": (23, 0, 16),
    "xmax": (23, 16, 16),
    "ymin": (24, 0, 16),
    "ymax": (24, 16, 16),
    "xc": (25, 0, 32),
    "yc": (26, 0, 32),
    "axis": (27, 0, 24),
    "direction": (28, 0, 24),
    "rotation": (29, 0, 24),
    "c21": (30, 0, 24),
    "overlap": (31, 0, 32),
    "area_small": (32, 0, 32),
    "area_large": (33, 0, 32),
    "part": (34, 0, 8),
    "parts": (34, 16, 8),
    "specks": (35, 0, 16),
    "parts_dropped": (35, 16, 16),
}
