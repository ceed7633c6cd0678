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
PROG_DEPTH = {0: 512, 1: 2048}   # program ROM words, without and with REMC
REGS_BLOCK = 256                 # the register file comes in block RAMs of 256 x 16 (iCE40)


def step_bound(n_lines, runs=None):
    """Instructions the program executes per record at most: the fixed part, then per candidate line its
    setup and direction (tests/test_program.py checks it over its frames, records times the bound). The
    post-frame benches derive their timeouts from it. With the runs of the part: the REMC build's, which
    passes over them once for the moments and once a line."""
    if runs is None:
        return 2500 + 1400 * n_lines
    return 12000 + 2800 * n_lines + 160 * runs * (n_lines + 1)


@lru_cache(maxsize=None)
def program(remc=0):
    """The program of the default build, or of the REMC build (SPEC 4.10)."""
    return compile_listing(LISTING, {"REMC": remc})


def hex_vector(words, width, per=32):
    """Verilog concatenation of the words, word 0 in the least significant bits, `per` words a literal (a
    line): one literal of the whole ROM would overflow Icarus' scanner."""
    def literal(chunk):
        value = 0
        for i, w in enumerate(chunk):
            value |= w << (i * width)
        return f"{len(chunk) * width}'h{value:0{(len(chunk) * width + 3) // 4}x}"
    chunks = [words[i:i + per] for i in range(0, len(words), per)]
    return "{" + ",\n    ".join(literal(c) for c in reversed(chunks)) + "}"


def prog_vh(prog, remc=0):
    """The program and the constants, as post_seq's parameters (POST_*, or POST_REMC_* for the REMC build)."""
    rom = PROG_DEPTH[remc]
    depth = -(-len(prog.regs_init) // REGS_BLOCK) * REGS_BLOCK
    if len(prog.words) > rom or depth > 1 << prog.addr_w:
        raise SystemExit(f"program of {len(prog.words)} words and {len(prog.regs_init)} limbs does not fit "
                         f"{rom} and {1 << prog.addr_w}")
    words = prog.words + [0] * (rom - len(prog.words))
    regs = prog.regs_init + [0] * (depth - len(prog.regs_init))
    pw, name = isa.word_w(prog.addr_w), "POST_REMC" if remc else "POST"
    source = "post_frame.lst built with REMC" if remc else "post_frame.lst"
    return "\n".join([
        "// SPDX-License-Identifier: Apache-2.0",
        f"// {HEADER}",
        f"// {source}: {len(prog.words)} instructions of {pw} bits, {len(prog.regs_init)} register-file limbs.",
        f"localparam {name}_AW = {prog.addr_w};",
        f"localparam {name}_PROG_DEPTH = {rom};",
        f"localparam {name}_REGS_DEPTH = {depth};",
        f"localparam {name}_PW = {pw};",
        f"localparam [{name}_PROG_DEPTH*{name}_PW-1:0] {name}_PROG = {hex_vector(words, pw)};",
        f"localparam [{name}_REGS_DEPTH*16-1:0] {name}_REGS = {hex_vector(regs, 16)};",
        ""])


def ports_vh(prog, remc_prog):
    lines = ["// SPDX-License-Identifier: Apache-2.0", f"// {HEADER}", "// The post-frame engine's address map (lirs/program/ports.py), in limbs of 16 bits: the",
             "// ports, and the register-file variables take_part loads and table_walk works on.", "/* verilator lint_off UNUSEDPARAM */"]
    for title, spaces in (("IN", ports.INPUTS), ("OUT", ports.OUTPUTS)):
        for space, fields in spaces.items():
            for name, (addr, limbs, width, _) in fields.items():
                key = f"P{title}_{space.upper()}_{name.upper()}"
                lines.append(f"localparam {key} = {addr}, {key}_LIMBS = {limbs};  // {width} bits")
    lines += [f"localparam PIN_DESC_LIMBS = {ports.DESC_LIMBS}, PIN_PAGE_BASE = {ports.PAGE_BASE};",
              f"localparam POUT_REC_HALVES = {ports.REC_HALVES};"]
    for name in ports.PART_VARS + ports.WALK_VARS:          # the same in both builds (globals come first)
        assert prog.symbols[name] == remc_prog.symbols[name], name
    lines += [f"localparam V_{name.upper()} = {p.symbols[name].addr}, V_{name.upper()}_LIMBS = "
              f"{p.symbols[name].limbs};" for p, names in ((prog, ports.PART_VARS + ports.WALK_VARS),
                                                          (remc_prog, ports.RUN_VARS)) for name in names]
    lines += ["/* verilator lint_on UNUSEDPARAM */", ""]
    return "\n".join(lines)


def outputs():
    base, remc = program(), program(remc=1)
    return {POST / "post_frame_prog.vh": prog_vh(base), POST / "post_frame_remc_prog.vh": prog_vh(remc, 1),
            POST / "post_ports.vh": ports_vh(base, remc)}
