# SPDX-License-Identifier: Apache-2.0
"""Synthesis and place-and-route of the RTL core with the pinned yowasp tools, and their report.

    python -m lirs.synth [--target NAME ...] [--seeds 1,2,3]     utilisation and Fmax of the core
    python -m lirs.synth --target ice40-hx8k --params 64,64,256,1  the same at MAX_W,MAX_H,MAX_RUNS,N_LINES
                                                                   (and MAX_PARTS, a fifth value)
    python -m lirs.synth --bitstream [--core-mhz 75]             ULX3S bitstream build/synth/ulx3s/ulx3s.bit

Every target runs Yosys (`synth_ecp5` / `synth_ice40`) then nextpnr in build/synth/<target>/ (yosys.log,
stat.json, netlist.json, nextpnr-s<seed>.log). ECP5 targets place `lirs_core` out of context; iCE40 has no
out-of-context flow, so its targets place rtl/synth/lirs_synth_top.v (a shift register feeds every core
input from one pin, the outputs are XOR-folded into another). Timing failures are reported, not fatal,
except for the bitstream, which must meet the PLL's clock.

Results merge into build/synth/summary.json and build/synth/summary.md (a run replaces only its own
targets). summary.json: {"tools": {tool: version}, "targets": {NAME: {
    "family", "device" (nextpnr device arguments), "top", "params" {MAX_W, MAX_H, MAX_RUNS, N_LINES, MAX_PARTS} (those the top declares),
    "out_of_context", "freq_target_mhz", "command" (reproduces the entry),
    "status": "pass" | "timing_fail" | "no_fit" | "error", "error" (first nextpnr/Yosys error or null),
    "fmax_mhz" {clock: MHz, best seed}, "seed", "seeds" [{"seed", "fmax_mhz" {clock: MHz}}],
    "resources" {"luts", "ffs", "bram", "dsp": {"used", "available"}},
    "nextpnr_cells" {cell type: [used, available]}, "yosys_cells" {cell type: count},
    "critical_paths" [{"clock", "delay_ns", "from", "to", "rtl" [file:line, ...]}],
    with --hierarchy also "hierarchy" (Yosys cells per module of a -noflatten netlist) and, for iCE40,
    "packed_cells" {instance: {"lut_ff", "lut", "ff", "carry": logic cells}} (see packed_cells)}}}
LUTs are nextpnr's logic cells (ECP5 TRELLIS_COMB: a LUT4 or half a CCU2C carry cell; iCE40 ICESTORM_LC),
FFs its TRELLIS_FF (ECP5) or Yosys' SB_DFF* count (iCE40, whose logic cells hold a LUT and a FF each).
"""

import argparse
import json
import re
import subprocess
import sys
from dataclasses import dataclass, field, replace
from pathlib import Path

from .errors import LirsError
from .fixed.params import Params

ROOT = Path(__file__).resolve().parents[2]
OUT = Path("build") / "synth"                      # relative: the yowasp tools write only under ROOT
BIN = Path(sys.executable).parent
CORE_DIRS = ("rtl", "rtl/post")                    # shared blocks and the streaming stage; the post-frame stage
CORE_SOURCES = sorted(p.relative_to(ROOT).as_posix() for d in CORE_DIRS for p in (ROOT / d).glob("*.v"))
CORE_INCLUDES = [f"-I{d}" for d in CORE_DIRS]
THIN_TOP = "rtl/synth/lirs_synth_top.v"
BOARD = "rtl/boards/ulx3s"
ECP5_25K = ["--25k", "--package", "CABGA381", "--speed", "6"]     # LFE5U-25F-6 (ULX3S)
ECP5_25K_8 = ["--25k", "--package", "CSFBGA285", "--speed", "8"]  # LFE5U-25F-8 (OrangeCrab)


@dataclass
class Target:
    family: str                  # "ecp5" or "ice40"
    device: list                 # nextpnr device arguments
    top: str
    freq: float                  # nextpnr --freq, MHz
    params: dict = field(default_factory=dict)
    extra: list = field(default_factory=list)      # sources beside rtl/*.v
    synth_opts: str = ""                           # extra synth_<family> options
    defines: list = field(default_factory=list)    # Verilog macros beside LIRS_<FAMILY>
    takes: tuple = tuple(vars(Params()))           # the core parameters the top declares


TARGETS = {
    "ecp5-25k": Target("ecp5", ECP5_25K, "lirs_core", 150),
    "ecp5-25k-8": Target("ecp5", ECP5_25K_8, "lirs_core", 150),
    # the REMC build (SPEC 4.10): the post-frame program with the correction
    "ecp5-25k-remc": Target("ecp5", ECP5_25K, "lirs_core", 150, params=dict(REMC=1)),
    "ice40-hx8k": Target("ice40", ["--hx8k", "--package", "ct256"], "lirs_synth_top", 50, extra=[THIN_TOP]),
    # VGA-sized: 640x480, 1024 runs, at VGA's pixel clock
    "ice40-up5k": Target("ice40", ["--up5k", "--package", "sg48"], "lirs_synth_top", 25, extra=[THIN_TOP],
                         params=dict(MAX_W=640, MAX_H=480, MAX_RUNS=1024, N_LINES=2, MAX_PARTS=8), synth_opts=" -dsp -spram",
                         defines=["LIRS_SPRAM"]),
    # the two stages alone (ports out of context): their own paths, without the line-table read between them
    "ecp5-25k-stream": Target("ecp5", ECP5_25K, "lirs_stream", 150, takes=("MAX_W", "MAX_H", "MAX_RUNS")),
    "ecp5-25k-post": Target("ecp5", ECP5_25K, "post_frame", 150),
}
DEFAULT_TARGETS = ["ecp5-25k", "ecp5-25k-8", "ecp5-25k-remc", "ice40-hx8k", "ice40-up5k"]

# nextpnr cell types behind the four headline resources
RESOURCE_CELLS = {
    "ecp5": {"luts": "TRELLIS_COMB", "ffs": "TRELLIS_FF", "bram": "DP16KD", "dsp": "MULT18X18D"},
    "ice40": {"luts": "ICESTORM_LC", "bram": "ICESTORM_RAM", "dsp": "ICESTORM_DSP"},
}


# ---------------------------------------------------------------------------------------- log parsing

UTIL_RE = re.compile(r"^Info:\s+(\w+):\s+(\d+)/\s*(\d+)\s+\d+%")
FMAX_RE = re.compile(r"Max frequency for clock\s+'([^']+)':\s+([\d.]+) MHz \((PASS|FAIL) at ([\d.]+) MHz\)")
CRIT_RE = re.compile(r"Critical path report for (?:clock '([^']+)'|cross-domain path '([^']+)' -> '([^']+)')")
STEP_RE = re.compile(r"^Info:\s+(?:logic|routing|setup|clk-to-q)\s+[-\d.]+\s+([-\d.]+)\s+(Source|Net)\s+(\S+)")
SINK_RE = re.compile(r"^Info:\s+Sink\s+(\S+)")
RTL_RE = re.compile(r"^Info:\s+((?:rtl|sim)/\S+?\.v):(\d+)")


def register_name(cell):
    """The RTL signal behind a nextpnr cell name: Yosys appends its mapping to the register's name."""
    name = re.split(r"_TRELLIS_|_SB_|_DP16KD|_MULT18X18D|_CCU2C|_LUT4|\$", cell, maxsplit=1)[0]
    return name.rstrip(".") or cell


def parse_nextpnr_log(text):
    """{"cells": {type: [used, avail]}, "fmax": {clock: (MHz, passed, target)}, "paths": [...],
    "errors": [...]} from a nextpnr (ECP5 or iCE40) log; the last report of each clock wins (post-route)."""
    cells, fmax, paths, errors = {}, {}, {}, []
    in_util, path = False, None
    for line in text.splitlines():
        if line.startswith("ERROR:"):
            errors.append(line[6:].strip())
        if "Device utilisation:" in line:
            in_util, cells = True, {}
            continue
        if in_util:
            m = UTIL_RE.match(line)
            if m:
                cells[m[1]] = [int(m[2]), int(m[3])]
                continue
            in_util = False
        m = FMAX_RE.search(line)
        if m:
            fmax[m[1]] = (float(m[2]), m[3] == "PASS", float(m[4]))
            continue
        m = CRIT_RE.search(line)
        if m:
            clock = m[1] or f"{m[2]} -> {m[3]}"
            path = dict(clock=clock, delay_ns=0.0, start=None, end=None, rtl=[])
            paths[clock] = path
            continue
        if path is None:
            continue
        m = STEP_RE.match(line)
        if m:
            path["delay_ns"] = float(m[1])
            if m[2] == "Source" and path["start"] is None:
                path["start"] = m[3]
            continue
        m = SINK_RE.match(line)
        if m:
            path["end"] = m[1]
            continue
        m = RTL_RE.match(line)
        if m:
            loc = f"{m[1]}:{m[2]}"
            if loc not in path["rtl"]:
                path["rtl"].append(loc)
            continue
        if re.match(r"^Info:\s+[\d.]+ ns logic, [\d.]+ ns routing", line):
            path = None
    out_paths = [dict(clock=p["clock"], delay_ns=p["delay_ns"], **{"from": register_name(p["start"] or "?")},
                      to=register_name(p["end"] or "?"), rtl=p["rtl"]) for p in paths.values()]
    return dict(cells=cells, fmax=fmax, paths=out_paths, errors=errors)


def yosys_cells(stat):
    """Cell counts by type of the whole design from `stat -json` ($-cells such as $scopeinfo left out)."""
    return {t: n for t, n in stat["design"]["num_cells_by_type"].items() if not t.startswith("$")}


def module_cells(stat):
    """{"design": cells of every instance, "modules": {module: its own cells}} of a -noflatten netlist."""
    own = {m.lstrip("\\"): {t: n for t, n in v["num_cells_by_type"].items() if not t.startswith("$")}
           for m, v in stat["modules"].items()}
    return dict(design=yosys_cells(stat), modules=own)


PASS_LUT = "0000000000000010"                      # nextpnr's route-through LUT: O = I0


def packed_cells(packed, depth=3):
    """iCE40 logic cells of a packed netlist (nextpnr --pack-only --write) by instance (the first `depth`
    levels of the cell's path) and kind: "lut_ff" a LUT and the flip-flop it feeds, "lut" a LUT alone,
    "ff" a flip-flop behind a route-through LUT (its input comes from a register, a RAM or a LUT with
    other loads, so it takes a cell of its own), "carry" a carry with no LUT."""
    out = {}
    for name, c in next(iter(packed["modules"].values()))["cells"].items():
        if c["type"] != "ICESTORM_LC":
            continue
        p, conn = c["parameters"], c["connections"]
        ff, carry = p["DFF_ENABLE"] == "1", p["CARRY_ENABLE"] == "1"
        inputs = sum(1 for pin in ("I0", "I1", "I2", "I3") if conn.get(pin))
        if ff and not carry and p["LUT_INIT"] == PASS_LUT and inputs == 1:
            kind = "ff"
        elif carry and int(p["LUT_INIT"], 2) == 0:
            kind = "carry"
        else:
            kind = "lut_ff" if ff else "lut"
        # the path is the name up to its last dot, before any Yosys-made part ($...: it may hold dots)
        inst = ".".join(name.split("$", 1)[0].split(".")[:-1][:depth]) or "(top)"
        row = out.setdefault(inst, dict(lut_ff=0, lut=0, ff=0, carry=0))
        row[kind] += 1
    return dict(sorted(out.items(), key=lambda kv: -sum(kv[1].values())))


def resources(family, cells, ycells):
    out = {}
    for key, cell in RESOURCE_CELLS[family].items():
        if cell in cells:
            out[key] = dict(used=cells[cell][0], available=cells[cell][1])
    if family == "ice40":
        out["ffs"] = dict(used=sum(n for t, n in ycells.items() if t.startswith("SB_DFF")), available=None)
        if "luts" in out:
            out["ffs"]["available"] = out["luts"]["available"]
    return out


# ---------------------------------------------------------------------------------------- tool runs

def tool(name):
    exe = BIN / f"yowasp-{name}"
    if not exe.exists():
        raise LirsError(f"{exe} not found: run make setup")
    return str(exe)


def run(cmd, log):
    """Run a yowasp tool in ROOT; its output goes to log (relative to ROOT). Returns the exit status."""
    with open(ROOT / log, "w") as fh:
        try:
            return subprocess.run(cmd, cwd=ROOT, stdout=fh, stderr=subprocess.STDOUT).returncode
        except OSError as exc:
            raise LirsError(f"cannot run {cmd[0]}: {exc.strerror}") from None


def yosys(family, top, sources, params, folder, opts="", tag="", defines=()):
    """Synthesise; returns (netlist path, `stat -json` of the result) or raises with Yosys' first error."""
    chparams = "".join(f"chparam -set {k} {v} {top}; " for k, v in params.items())
    netlist, stat, log = folder / f"netlist{tag}.json", folder / f"stat{tag}.json", folder / f"yosys{tag}.log"
    macros = " ".join(f"-D{d}" for d in [f"LIRS_{family.upper()}", *defines])
    script = (f"read_verilog {macros} {' '.join(CORE_INCLUDES)} {' '.join(sources)}; {chparams}"
              f"synth_{family} -top {top}{opts} -json {netlist}; tee -q -o {stat} stat -json")
    if run([tool("yosys"), "-q", "-l", str(log), "-p", script], log.with_suffix(".out")):
        text = (ROOT / log).read_text(errors="replace")
        raise LirsError("Yosys failed: " + next((ln for ln in text.splitlines() if "ERROR" in ln), f"see {log}"))
    return netlist, json.loads((ROOT / stat).read_text())


def nextpnr(family, device, netlist, freq, seed, log, extra=()):
    cmd = [tool(f"nextpnr-{family}"), *device, "--json", str(netlist), "--freq", str(freq), "--seed", str(seed),
           *extra]
    status = run(cmd, log)
    return status, parse_nextpnr_log((ROOT / log).read_text(errors="replace"))


def synth_target(name, t, seeds, command, hierarchy=False):
    folder = OUT / name
    (ROOT / folder).mkdir(parents=True, exist_ok=True)
    params = {k: v for k, v in {**vars(Params()), **t.params}.items() if k in t.takes}
    entry = dict(family=t.family, device=t.device, top=t.top, params=params,
                 out_of_context=t.family == "ecp5", freq_target_mhz=t.freq,
                 command=command,
                 status="error", error=None, fmax_mhz={}, seed=None, seeds=[], resources={},
                 nextpnr_cells={}, yosys_cells={}, critical_paths=[])
    try:
        netlist, stat = yosys(t.family, t.top, CORE_SOURCES + t.extra, t.params, folder, t.synth_opts,
                              defines=t.defines)
        entry["yosys_cells"] = yosys_cells(stat)
        if hierarchy:
            _, stat = yosys(t.family, t.top, CORE_SOURCES + t.extra, t.params, folder, t.synth_opts + " -noflatten",
                            "-hier", defines=t.defines)
            entry["hierarchy"] = module_cells(stat)
            if t.family == "ice40":
                packed = folder / "packed.json"
                if not nextpnr(t.family, t.device, netlist, t.freq, 1, folder / "nextpnr-pack.log",
                               ["--pcf-allow-unconstrained", "--pack-only", "--write", str(packed)])[0]:
                    entry["packed_cells"] = packed_cells(json.loads((ROOT / packed).read_text()))
    except LirsError as exc:
        entry["error"] = str(exc)
        return entry
    extra = ["--out-of-context"] if entry["out_of_context"] else ["--pcf-allow-unconstrained"]
    best = None
    for seed in seeds:
        status, rep = nextpnr(t.family, t.device, netlist, t.freq, seed, folder / f"nextpnr-s{seed}.log",
                              extra + ["--timing-allow-fail"])
        fmax = {clk: f for clk, (f, _, _) in rep["fmax"].items()}
        entry["seeds"].append(dict(seed=seed, fmax_mhz=fmax))
        entry["nextpnr_cells"] = rep["cells"] or entry["nextpnr_cells"]
        if status or not fmax:
            entry["status"] = "no_fit" if rep["cells"] and any(u > a for u, a in rep["cells"].values()) else "error"
            entry["error"] = (rep["errors"] or [f"nextpnr exit status {status}"])[0]
            continue
        if best is None or min(fmax.values()) > min(best[0].values()):
            best = (fmax, seed, rep)
    entry["resources"] = resources(t.family, entry["nextpnr_cells"], entry["yosys_cells"])
    if best:
        fmax, entry["seed"], rep = best
        entry.update(fmax_mhz=fmax, critical_paths=sorted(rep["paths"], key=lambda p: -p["delay_ns"]), error=None,
                     status="pass" if all(ok for _, ok, _ in rep["fmax"].values()) else "timing_fail")
    return entry


def bitstream(core_mhz):
    """ULX3S bitstream at core_mhz (a multiple of 25 the PLL makes from the 25 MHz oscillator)."""
    if core_mhz % 25 or not 50 <= core_mhz <= 150:
        raise LirsError("--core-mhz must be a multiple of 25 in 50..150")
    folder = OUT / "ulx3s"
    (ROOT / folder).mkdir(parents=True, exist_ok=True)
    board = sorted(p.relative_to(ROOT).as_posix() for p in (ROOT / BOARD).glob("*.v"))
    netlist, stat = yosys("ecp5", "ulx3s_top", CORE_SOURCES + board, {"CLK_MULT": core_mhz // 25}, folder)
    ycells = yosys_cells(stat)
    config, bit = folder / "ulx3s.config", folder / "ulx3s.bit"
    status, rep = nextpnr("ecp5", ECP5_25K, netlist, core_mhz, 1, folder / "nextpnr-s1.log",
                          ["--lpf", f"{BOARD}/ulx3s.lpf", "--textcfg", str(config)])
    entry = dict(family="ecp5", device=ECP5_25K, top="ulx3s_top", params=vars(Params()), out_of_context=False,
                 freq_target_mhz=core_mhz, command=f"python -m lirs.synth --bitstream --core-mhz {core_mhz}",
                 status="pass" if not status else "timing_fail" if rep["fmax"] else "error",
                 error=(rep["errors"] or [None])[0], seed=1,
                 fmax_mhz={c: f for c, (f, _, _) in rep["fmax"].items()}, nextpnr_cells=rep["cells"],
                 yosys_cells=ycells, critical_paths=sorted(rep["paths"], key=lambda p: -p["delay_ns"]),
                 resources=resources("ecp5", rep["cells"], ycells))
    entry["seeds"] = [dict(seed=1, fmax_mhz=entry["fmax_mhz"])]
    if not status and run([tool("ecppack"), "--compress", str(config), str(bit)], folder / "ecppack.log"):
        entry.update(status="error", error="ecppack failed, see " + str(folder / "ecppack.log"))
    return entry


# ---------------------------------------------------------------------------------------- report

def tool_versions():
    out = {}
    for name, flag in (("yosys", "-V"), ("nextpnr-ecp5", "--version"), ("nextpnr-ice40", "--version")):
        try:
            done = subprocess.run([tool(name), flag], cwd=ROOT, capture_output=True, text=True)
            out[name] = ((done.stdout + done.stderr).strip().splitlines() or ["?"])[0]
        except (OSError, LirsError):
            out[name] = "missing"
    return out


def markdown(summary):
    def res(r, key):
        v = r["resources"].get(key)
        return f"{v['used']} / {v['available']}" if v and v["available"] else str(v["used"]) if v else "-"

    lines = ["| target | top | MAX_W x MAX_H, MAX_RUNS, N_LINES, MAX_PARTS | LUT | FF | block RAM | DSP | Fmax (MHz) | "
             "target (MHz) | status |", "|---|---|---|---:|---:|---:|---:|---:|---:|---|"]
    for name, r in summary["targets"].items():
        p = r["params"]
        fmax = ", ".join(f"{f:.1f}" if len(r["fmax_mhz"]) == 1 else f"{c} {f:.1f}" for c, f in r["fmax_mhz"].items())
        top = r["top"] + (" (out of context)" if r["out_of_context"] else "")
        shape = ", ".join(str(p[k]) for k in ("MAX_RUNS", "N_LINES", "MAX_PARTS") if k in p)
        lines.append(f"| {name} | {top} | {p['MAX_W']}x{p['MAX_H']}, {shape} | "
                     f"{res(r, 'luts')} | {res(r, 'ffs')} | {res(r, 'bram')} | {res(r, 'dsp')} | {fmax or '-'} | "
                     f"{r['freq_target_mhz']:g} | {r['status']}{': ' + r['error'] if r['error'] else ''} |")
    lines += ["", "Critical paths (slowest clock of each target):", ""]
    for name, r in summary["targets"].items():
        for p in r["critical_paths"][:1]:
            lines.append(f"- {name}, {p['clock']}: {p['delay_ns']:.2f} ns from `{p['from']}` to `{p['to']}` "
                         f"({', '.join(p['rtl'][:6]) or 'no RTL location'})")
    hier = {n: r for n, r in summary["targets"].items() if r.get("hierarchy")}
    if hier:
        lines += ["", "Yosys cells of the flattened netlist against the same design synthesised without "
                  "flattening (every module kept whole):", ""]
    for name, r in hier.items():
        flat, kept = r["yosys_cells"], r["hierarchy"]["design"]
        cells = ", ".join(f"{t} {flat.get(t, 0)} / {kept.get(t, 0)}" for t in sorted(set(flat) | set(kept)))
        lines.append(f"- {name}: {cells}")
    for name, r in summary["targets"].items():
        if r.get("packed_cells"):
            lines += ["", f"{name}, logic cells after packing (nextpnr --pack-only) by instance: a LUT with "
                      "its flip-flop, a LUT alone, a flip-flop alone, a carry alone:", "",
                      "| instance | LUT+FF | LUT | FF | carry | cells |", "|---|---:|---:|---:|---:|---:|"]
            lines += [f"| {i} | {k['lut_ff']} | {k['lut']} | {k['ff']} | {k['carry']} | {sum(k.values())} |"
                      for i, k in r["packed_cells"].items()]
    return "\n".join(lines) + "\n"


def write_summary(entries):
    path = ROOT / OUT / "summary.json"
    summary = json.loads(path.read_text()) if path.exists() else {"targets": {}}
    summary["tools"] = tool_versions()
    summary["targets"].update(entries)
    path.write_text(json.dumps(summary, indent=1) + "\n")
    (ROOT / OUT / "summary.md").write_text(markdown(summary))
    return summary


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m lirs.synth", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--target", action="append", choices=list(TARGETS), help="default: all")
    ap.add_argument("--seeds", default="1", help="nextpnr placer seeds, e.g. 1,2,3; the best is reported")
    ap.add_argument("--params", metavar="W,H,RUNS,LINES[,PARTS]", help="core parameters instead of the target's")
    ap.add_argument("--hierarchy", action="store_true",
                    help="also synthesise without flattening and report the cells of every module")
    ap.add_argument("--bitstream", action="store_true", help="build the ULX3S bitstream instead")
    ap.add_argument("--core-mhz", type=int, default=75, help="ULX3S core clock (default 75)")
    args = ap.parse_args(argv)
    try:
        seeds = [int(s) for s in args.seeds.split(",") if s]
        if args.bitstream:
            entries = {"ulx3s": bitstream(args.core_mhz)}
        else:
            entries = {}
            for base in args.target or DEFAULT_TARGETS:
                name, t = base, TARGETS[base]
                options = (f" --params {args.params}" if args.params else "") + (f" --seeds {args.seeds}"
                                                                                 if seeds != [1] else "")
                if args.params:
                    p = Params(*(int(v) for v in args.params.split(",")))
                    name = f"{base}-{p.MAX_W}x{p.MAX_H}-r{p.MAX_RUNS}-l{p.N_LINES}-p{p.MAX_PARTS}"
                    t = replace(t, params=vars(p))
                options += " --hierarchy" if args.hierarchy else ""
                entries[name] = synth_target(name, t, seeds, f"python -m lirs.synth --target {base}{options}",
                                             args.hierarchy)
        summary = write_summary(entries)
    except (LirsError, ValueError, TypeError) as exc:
        print(f"lirs.synth: error: {exc}", file=sys.stderr)
        return 2
    print(markdown({"targets": {k: summary["targets"][k] for k in entries}}), end="")
    bad = [k for k, e in entries.items() if e["status"] == "error" or (args.bitstream and e["status"] != "pass")]
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
