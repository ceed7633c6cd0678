# SPDX-License-Identifier: Apache-2.0
"""Golden vector files: what C++ benches (HLS C-simulation, the Verilator harness) replay without Python.

A case is two files in one folder:

NAME.beats   binary, 2 bytes per beat: tdata, then flags (bit 0 tuser, bit 1 tlast).
NAME.vec     text, one directive per line, fields separated by single spaces, '#' starts a comment:
    lirs-vectors 3
    params MAX_W MAX_H MAX_RUNS N_LINES MAX_PARTS REMC
    beats FILE COUNT
    write BEAT REG VALUE        register write before beat BEAT (REG by name as in layout.toml, VALUE decimal)
    reset BEAT                  synchronous reset before beat BEAT
    record I W0 ... W35         expected record I: 36 words, 8 hex digits each (one per kept part)
    inter I KEY V ...           intermediate values of record I (decimal), for locating a mismatch:
        moments m00 m10 m01 m20 m11 m02 m30 m21 m12 m03
        rowsum Y s0 s1 s2 s3                (lines with part pixels)
        run K Y XA XB                       (stored line table)
        central A B C T Re Im
        centroid xc yc cx2 cy2
        axis shift a b t z2 mag axis isotropic
        line N phi C S D
        split N NP XP YP NQ XQ YQ
        splitrow N Y NP XP YP NQ XQ YQ      (lines with runs)
        overlap V
        direction dx dy z angle
        (a part corrected by REMC, SPEC 4.10, has no split and splitrow lines; its direction line is
        remc_direction's)
Directives after `beats` appear in stream order: all writes/resets for beat B come before B's records.
"""

import subprocess
import tempfile
from pathlib import Path

import numpy as np

from ..errors import LirsError
from .core import Core
from .params import Params

MAGIC = "lirs-vectors 3"             # 3: REMC in the params line


def beats_bytes(data, user, last):
    out = np.empty((len(data), 2), dtype=np.uint8)
    out[:, 0] = data
    out[:, 1] = np.asarray(user, np.uint8) | (np.asarray(last, np.uint8) << 1)
    return out.tobytes()


def _inter_lines(i, inter):
    out = []

    def add(key, *values):
        out.append(f"inter {i} {key} " + " ".join(str(int(v)) for v in values))

    m = inter["moments"]
    add("moments", *m.values())
    for y, s in enumerate(inter["row_sums"].T):
        if s[0]:
            add("rowsum", y, *s)
    for k, (y, a, b) in enumerate(zip(*inter["table"])):
        add("run", k, y, a, b)
    if "central" in inter:
        add("central", *inter["central"].values())
        add("centroid", *inter["centroid"].values())
        ax = inter["axis"]
        add("axis", ax["shift"], ax["a"], ax["b"], ax["t"], ax["z2"], ax["mag"], ax["axis"], ax["isotropic"])
        for n, ln in enumerate(inter["lines"], 1):
            add("line", n, ln["phi"], ln["C"], ln["S"], ln["D"])
    for n, sp in enumerate(inter.get("splits", []) if "split_rows" in inter else [], 1):   # REMC: none
        add("split", n, *sp.values())
        rows = inter["split_rows"][n - 1]
        for y in np.unique(inter["table"][0]):
            add("splitrow", n, y, *(rows[k][y] for k in sp))
    if "overlap" in inter:
        add("overlap", inter["overlap"])
    if "direction" in inter:
        d = inter["direction"]
        add("direction", d["dx"], d["dy"], d["z"], d["angle"])
    return out


def write_case(folder, name, events, params=None, expect=True):
    """Write NAME.vec / NAME.beats for the events; with expect, the golden model's records and
    intermediate values are included and its results returned, else only the stimulus (returns None).

    events: ("write", REG, value), ("reset",) or ("beats", tdata, tuser, tlast), in stream order.
    """
    params = params or Params()
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    core = Core(params, per_row=True) if expect else None
    lines, chunks, results, beat = [], [], [], 0
    for ev in events:
        if ev[0] == "write":
            lines.append(f"write {beat} {ev[1]} {int(ev[2])}")
            if core:
                core.write(ev[1], ev[2])
        elif ev[0] == "reset":
            lines.append(f"reset {beat}")
            if core:
                core.reset()
        else:
            data, user, last = ev[1:]
            chunks.append(beats_bytes(data, user, last))
            for r in core.feed(data, user, last) if core else ():
                i = len(results)
                results.append(r)
                lines.append(f"record {i} " + " ".join(f"{w:08x}" for w in r.words))
                lines += _inter_lines(i, r.inter)
            beat += len(data)
    (folder / f"{name}.beats").write_bytes(b"".join(chunks))
    head = [MAGIC, f"params {params.MAX_W} {params.MAX_H} {params.MAX_RUNS} {params.N_LINES} {params.MAX_PARTS} "
            f"{params.REMC}", f"beats {name}.beats {beat}"]
    (folder / f"{name}.vec").write_text("\n".join(head + lines) + "\n")
    return results if expect else None


def read_case(path):
    """(params, events, expected record words) of a .vec file; events replay the stream in order."""
    path = Path(path)
    try:
        text = path.read_text().splitlines()
    except OSError as exc:
        raise LirsError(f"cannot read {path}: {exc.strerror}") from None
    if not text or text[0] != MAGIC:
        raise LirsError(f"{path} is not a lirs vector file")
    params, events, records, beats, pos = None, [], [], None, 0
    try:
        for line in text[1:]:
            f = line.split()
            if not f or f[0].startswith("#") or f[0] == "inter":
                continue
            if f[0] == "params":
                if len(f) != 7:
                    raise LirsError(f"{path}: the params line needs MAX_W MAX_H MAX_RUNS N_LINES MAX_PARTS REMC")
                params = Params(*map(int, f[1:7]))
            elif f[0] == "beats":
                raw = np.frombuffer((path.parent / f[1]).read_bytes(), dtype=np.uint8).reshape(-1, 2)
                if len(raw) != int(f[2]):
                    raise LirsError(f"{f[1]} holds {len(raw)} beats, not {f[2]}")
                beats = (raw[:, 0], (raw[:, 1] & 1).astype(bool), (raw[:, 1] & 2).astype(bool))
            elif f[0] in ("write", "reset"):
                at = int(f[1])
                if at > pos:
                    events.append(("beats",) + tuple(b[pos:at] for b in beats))
                    pos = at
                events.append(("write", f[2], int(f[3])) if f[0] == "write" else ("reset",))
            elif f[0] == "record":
                records.append([int(w, 16) for w in f[2:]])
            else:
                raise LirsError(f"{path}: unknown directive {f[0]!r}")
    except (ValueError, IndexError, OSError) as exc:
        raise LirsError(f"{path}: malformed vector file ({exc})") from None
    if beats is not None and pos < len(beats[0]):
        events.append(("beats",) + tuple(b[pos:] for b in beats))
    return params, events, records


def replay(exe, events, params, what):
    """Run a C++ bench (the HLS runner or the Verilator harness) over events written as a case.

    Returns the record words of every frame and, per record, the bench's extra numbers (its
    `latency I CYCLES` lines) as dicts.
    """
    with tempfile.TemporaryDirectory(prefix="lirs-case-") as tmp:
        write_case(tmp, "case", events, params, expect=False)
        try:
            done = subprocess.run([str(exe), str(Path(tmp) / "case.vec")], capture_output=True, text=True)
        except OSError as exc:
            raise LirsError(f"cannot run the {what}: {exc.strerror}") from None
    if done.returncode:
        last = (done.stderr.strip().splitlines() or [f"exit status {done.returncode}"])[-1]
        raise LirsError(f"{what} failed: {last}")
    return parse_records(done.stdout)


def parse_records(stdout):
    """Record words and per-record extras ({"latency_cycles": n}) from a C++ bench's `record` and
    `latency` lines."""
    records, extras = [], []
    for line in stdout.splitlines():
        f = line.split()
        if f[0] == "record":
            records.append([int(w, 16) for w in f[2:]])
            extras.append({})
        elif f[0] == "latency":
            extras[int(f[1])]["latency_cycles"] = int(f[2])
    return records, extras
