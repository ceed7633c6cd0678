"""Generate the register map, flags and record layout for Python, C++ and Verilog from layout.toml.

    python -m lirs.fixed.gen_layout [--check]

writes lirs/fixed/layout.py, hls/lirs_layout.h and rtl/lirs_layout.vh; --check only reports
whether they are up to date (exit 1 if not).
"""

import argparse
import sys
import tomllib
from pathlib import Path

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
    lines = [f'"""{HEADER}"""', "", f"VERSION = {spec['version']}", f"RECORD_WORDS = {spec['record_words']}", ""]
    lines.append("# flag name -> bit of the record's flags field")
    lines.append("FLAGS = {")
    lines += [f'    "{f["name"]}": {f["bit"]},  # {f["doc"]}' for f in spec["flag"]]
    lines += ["}", "", "# register name -> (byte offset, access, reset value, width in bits)", "REGS = {"]
    lines += [f'    "{r["name"]}": (0x{r["offset"]:02X}, "{r["access"]}", 0x{r["reset"]:X}, {r["width"]}),  # {r["doc"]}'
              for r in spec["reg"]]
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
    lines = [f"{comment} {HEADER}", f"{d}ifndef {guard}", f"{d}define {guard}", "",
             f"{d}define LIRS_LAYOUT_VERSION {spec['version']}", f"{d}define LIRS_RECORD_WORDS {spec['record_words']}", ""]
    lines += [f"{d}define LIRS_FLAG_{f['name'].upper()} {f['bit']}  {comment} {f['doc']}" for f in spec["flag"]]
    lines.append("")
    for r in spec["reg"]:
        n = r["name"]
        lines.append(f"{d}define LIRS_REG_{n} {offset(r['offset'])}  {comment} {r['access']}: {r['doc']}")
        lines.append(f"{d}define LIRS_REG_{n}_RESET {reset(r['reset'])}")
        lines.append(f"{d}define LIRS_REG_{n}_WIDTH {r['width']}")
    lines.append("")
    for f in spec["field"]:
        n = f["name"].upper()
        lines += [f"{d}define LIRS_FIELD_{n}_{k.upper()} {f[k]}" for k in ("word", "lsb", "width")]
    lines += ["", f"{d}endif", ""]
    return "\n".join(lines)


def outputs(spec):
    return {
        HERE / "layout.py": python_module(spec),
        REPO / "hls" / "lirs_layout.h": header(spec, "c"),
        REPO / "rtl" / "lirs_layout.vh": header(spec, "verilog"),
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
