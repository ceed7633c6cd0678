# SPDX-License-Identifier: Apache-2.0
"""Generate the interface and the widths of the contract for Python, C++ and Verilog.

    python -m lirs.fixed.gen_layout [--check]

From layout.toml (register map, flags, record layout): lirs/fixed/layout.py, hls/lirs_layout.h and
rtl/lirs_layout.vh. From params.py (parameter ranges, contract constants, the widths of SPEC section 2):
hls/lirs_widths.h, rtl/lirs_widths.vh and rtl/lirs_check_params.v. --check only reports whether they are
up to date (exit 1 if not).
"""

import argparse
import ast
import sys
import tomllib
from pathlib import Path

from .params import CONSTANTS, RANGES, WIDTHS

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "layout.toml"
REPO = HERE.parents[2]
HEADER = "Generated from reference/lirs/fixed/layout.toml by lirs.fixed.gen_layout; do not edit."


def load():
    spec = tomllib.loads(SOURCE.read_text())
    words = spec["record_words"]
    seen = set()
    for f in spec["field"]:
        bits = range(f["word"] * 32 + f["lsb"], f["word"] * 32 + f["lsb"] + f["width"])
        if seen.intersection(bits) or bits.stop > words * 32:
            raise SystemExit(f"layout.toml: field {f['name']} overlaps another or leaves the record")
        seen.update(bits)
    return spec


def python_module(spec):
    lines = ["# SPDX-License-Identifier: Apache-2.0", f'"""{HEADER}"""', "", f"VERSION = {spec['version']}", f"RECORD_WORDS = {spec['record_words']}", ""]
    lines.append("# flag name -> bit of the record's flags field")
    lines.append("FLAGS = {")
    lines += [f'    "{f["name"]}": {f["bit"]},  # {f["doc"]}' for f in spec["flag"]]
    lines += ["}", "", "# register name -> (byte offset, access, reset value, width in bits)", "REGS = {"]
    lines += [f'    "{r["name"]}": (0x{r["offset"]:02X}, "{r["access"]}", 0x{r["reset"]:X}, {r["width"]}),  # {r["doc"]}'
              for r in spec["reg"]]
    lines += ["}", "", "# registers of an optional part of the core: name -> the build option (Params) that has them",
              "OPTIONAL = {"]
    lines += [f'    "{r["name"]}": "{r["option"]}",' for r in spec["reg"] if "option" in r]
    lines += ["}", "", "# record field name -> (word, lsb, width in bits); wide fields span words, LS word first",
              "FIELDS = {"]
    lines += [f'    "{f["name"]}": ({f["word"]}, {f["lsb"]}, {f["width"]}),' for f in spec["field"]]
    lines += ["}", ""]
    return "\n".join(lines)


# C and Verilog headers differ only in syntax: (comment, directive, guard, hex offset, hex reset) per language
SYNTAX = {
    "c": ("//", "#", "LIRS_LAYOUT_H", lambda v: f"0x{v:02X}", lambda v: f"0x{v:X}u"),
    "verilog": ("//", "`", "LIRS_LAYOUT_VH", lambda v: f"8'h{v:02X}", lambda v: f"32'h{v:X}"),
}


def header(spec, lang):
    comment, d, guard, offset, reset = SYNTAX[lang]
    lines = [f"{comment} SPDX-License-Identifier: Apache-2.0", f"{comment} {HEADER}", f"{d}ifndef {guard}", f"{d}define {guard}", "",
             f"{d}define LIRS_LAYOUT_VERSION {spec['version']}", f"{d}define LIRS_RECORD_WORDS {spec['record_words']}", ""]
    lines += [f"{d}define LIRS_FLAG_{f['name'].upper()} {f['bit']}  {comment} {f['doc']}" for f in spec["flag"]]
    lines.append("")
    for r in spec["reg"]:
        n = r["name"]
        # a register of an optional part exists only in cores built with that option (e.g. REMC = 1)
        access = f"{r['access']}, {r['option'].upper()} builds only" if "option" in r else r["access"]
        lines.append(f"{d}define LIRS_REG_{n} {offset(r['offset'])}  {comment} {access}: {r['doc']}")
        lines.append(f"{d}define LIRS_REG_{n}_RESET {reset(r['reset'])}")
        lines.append(f"{d}define LIRS_REG_{n}_WIDTH {r['width']}")
    lines.append("")
    for f in spec["field"]:
        n = f["name"].upper()
        lines += [f"{d}define LIRS_FIELD_{n}_{k.upper()} {f[k]}" for k in ("word", "lsb", "width")]
    lines += ["", f"{d}endif", ""]
    return "\n".join(lines)


WIDTHS_HEADER = "Generated from reference/lirs/fixed/params.py by lirs.fixed.gen_layout; do not edit."
# the width table's functions in each language (max takes any number of arguments)
FUNCS = {"c": {"clog2": "clog2", "bitlen": "bitlen"}, "verilog": {"clog2": "$clog2", "bitlen": None}}


def expression(expr, lang):
    """A width expression of params.WIDTHS in C++ or Verilog syntax."""
    def emit(node):
        if isinstance(node, ast.BinOp):
            op = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*"}[type(node.op)]
            return f"{emit(node.left)} {op} {emit(node.right)}"
        if isinstance(node, ast.Name):
            return node.id
        if isinstance(node, ast.Constant):
            return str(node.value)
        name, args = node.func.id, [emit(a) for a in node.args]
        if name == "max":
            out = args[0]
            for a in args[1:]:
                out = f"{'imax' if lang == 'c' else 'lirs_max'}({out}, {a})"
            return out
        if name == "bitlen" and lang == "verilog":
            return f"$clog2({args[0]} + 1)"
        return f"{FUNCS[lang][name]}({args[0]})"
    return emit(ast.parse(expr, mode="eval").body)


def widths_c():
    lines = ["// SPDX-License-Identifier: Apache-2.0", f"// {WIDTHS_HEADER}", "// Included by lirs_params.h inside namespace lirs, after MAX_W, MAX_H, MAX_RUNS, N_LINES, MAX_PARTS.",
             "#ifndef LIRS_WIDTHS_H", "#define LIRS_WIDTHS_H", ""]
    lines += [f'static_assert({lo} <= {n} && {n} <= {hi}, "{n} must lie in {lo}..{hi}");' for n, lo, hi in RANGES]
    lines += ["", "// contract constants (SPEC section 1)"]
    lines += [f"constexpr int {n} = {v};" for n, v in CONSTANTS.items()]
    lines += ["", "// SPEC section 2"]
    lines += [f"constexpr int {n} = {expression(e, 'c')};" for n, e in WIDTHS]
    return "\n".join(lines + ["", "#endif", ""])


def widths_verilog():
    lines = ["// SPDX-License-Identifier: Apache-2.0", f"// {WIDTHS_HEADER}",
             "// Include inside a module with the parameters MAX_W, MAX_H and MAX_RUNS (their ranges are checked by",
             "// lirs_check_params): the contract constants and every width of SPEC section 2.",
             "/* verilator lint_off UNUSEDPARAM */",
             "function integer lirs_max(input integer a, input integer b);",
             "    lirs_max = (a > b) ? a : b;",
             "endfunction"]
    lines += [f"localparam {n} = {v};" for n, v in CONSTANTS.items()]
    lines += [f"localparam {n} = {expression(e, 'verilog')};" for n, e in WIDTHS]
    return "\n".join(lines + ["/* verilator lint_on UNUSEDPARAM */", ""])


def check_params_verilog():
    lines = ["// SPDX-License-Identifier: Apache-2.0", f"// {WIDTHS_HEADER}", "`default_nettype none",
             "// The parameter ranges of SPEC section 1, checked at elaboration: every module with these parameters",
             "// instantiates it. Tools with elaboration tasks stop on $error; older ones (Icarus 11) on the",
             "// missing module lirs_invalid_parameter.",
             "module lirs_check_params #(",
             ",\n".join(f"    parameter {n} = {hi}" for n, _, hi in RANGES), ") ();", "    generate"]
    for n, lo, hi in RANGES:
        lines += [f"        if ({n} < {lo} || {n} > {hi}) begin : g_bad_{n.lower()}",
                  "`ifndef __ICARUS__",
                  f'            $error("%m: {n} = %0d lies outside {lo}..{hi}", {n});',
                  "`endif",
                  "            lirs_invalid_parameter u_stop ();",
                  "        end"]
    return "\n".join(lines + ["    endgenerate", "endmodule", "`default_nettype wire", ""])


def outputs(spec):
    return {
        HERE / "layout.py": python_module(spec),
        REPO / "hls" / "lirs_layout.h": header(spec, "c"),
        REPO / "rtl" / "lirs_layout.vh": header(spec, "verilog"),
        REPO / "hls" / "lirs_widths.h": widths_c(),
        REPO / "rtl" / "lirs_widths.vh": widths_verilog(),
        REPO / "rtl" / "lirs_check_params.v": check_params_verilog(),
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="only check that the outputs are up to date")
    args = ap.parse_args(argv)
    stale = []
    for path, text in outputs(load()).items():
        if not path.exists() or path.read_text() != text:
            stale.append(path)
            if not args.check:
                path.write_text(text)
    if args.check and stale:
        print("out of date: " + ", ".join(str(p.relative_to(REPO)) for p in stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
