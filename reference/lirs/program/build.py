# SPDX-License-Identifier: Apache-2.0
"""The post-frame program of the repository and the Verilog files generated from it."""

from functools import lru_cache
from pathlib import Path

from . import isa, ports
from .compiler import compile_listing

REPO = Path(__file__).resolve().parents[3]
POST = REPO / "rtl" / "post"
LISTING = POST / "post_frame.lst"
HEADER = "Generated from rtl/post/post_frame.lst by python -m lirs.program; do not edit."
PROG_DEPTH = 512                 # program ROM words
REGS_BLOCK = 256                 # the register file comes in block RAMs of 256 x 16 (iCE40)


def step_bound(n_lines):
    """Instructions the program executes per record at most: the fixed part, then per candidate line its
    setup and direction (tests/test_program.py checks it over its frames, records times the bound). The
    post-frame benches derive their timeouts from it."""
    return 2500 + 1400 * n_lines


@lru_cache(maxsize=None)
def program():
    return compile_listing(LISTING)


def hex_vector(words, width):
    """Verilog literal of the concatenation, word 0 in the least significant bits."""
    value = 0
    for i, w in enumerate(words):
        value |= w << (i * width)
    return f"{len(words) * width}'h{value:0{(len(words) * width + 3) // 4}x}"


def prog_vh(prog):
    """The program and the constants, as post_seq's parameters."""
    depth = -(-len(prog.regs_init) // REGS_BLOCK) * REGS_BLOCK
    if len(prog.words) > PROG_DEPTH or depth > 1 << isa.ADDR_W:
        raise SystemExit(f"program of {len(prog.words)} words and {len(prog.regs_init)} limbs does not fit "
                         f"{PROG_DEPTH} and {1 << isa.ADDR_W}")
    words = prog.words + [0] * (PROG_DEPTH - len(prog.words))
    regs = prog.regs_init + [0] * (depth - len(prog.regs_init))
    return "\n".join([
        "// SPDX-License-Identifier: Apache-2.0",
        f"// {HEADER}",
        f"// {len(prog.words)} instructions of {isa.WORD_W} bits, {len(prog.regs_init)} register-file limbs.",
        f"localparam POST_PROG_DEPTH = {PROG_DEPTH};",
        f"localparam POST_REGS_DEPTH = {depth};",
        f"localparam POST_PW = {isa.WORD_W};",
        f"localparam [POST_PROG_DEPTH*POST_PW-1:0] POST_PROG = {hex_vector(words, isa.WORD_W)};",
        f"localparam [POST_REGS_DEPTH*16-1:0] POST_REGS = {hex_vector(regs, 16)};",
        ""])


def ports_vh(prog):
    lines = ["// SPDX-License-Identifier: Apache-2.0", f"// {HEADER}", "// The post-frame engine's address map (lirs/program/ports.py), in limbs of 16 bits: the",
             "// ports, and the register-file variables take_part loads and table_walk works on.", "/* verilator lint_off UNUSEDPARAM */"]
    for title, spaces in (("IN", ports.INPUTS), ("OUT", ports.OUTPUTS)):
        for space, fields in spaces.items():
            for name, (addr, limbs, width, _) in fields.items():
                key = f"P{title}_{space.upper()}_{name.upper()}"
                lines.append(f"localparam {key} = {addr}, {key}_LIMBS = {limbs};  // {width} bits")
    lines += [f"localparam PIN_DESC_LIMBS = {ports.DESC_LIMBS}, PIN_PAGE_BASE = {ports.PAGE_BASE};",
              f"localparam POUT_REC_HALVES = {ports.REC_HALVES};"]
    lines += [f"localparam V_{name.upper()} = {prog.symbols[name].addr}, V_{name.upper()}_LIMBS = "
              f"{prog.symbols[name].limbs};" for name in ports.PART_VARS + ports.WALK_VARS]
    lines += ["/* verilator lint_on UNUSEDPARAM */", ""]
    return "\n".join(lines)


def outputs(prog):
    return {POST / "post_frame_prog.vh": prog_vh(prog), POST / "post_ports.vh": ports_vh(prog)}
