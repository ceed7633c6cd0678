# SPDX-License-Identifier: Apache-2.0
"""The HLS core in C simulation (hls/: g++ against the Xilinx ap_types headers) as an engine.

`run_events(events, params)` writes the events as a golden-vector case without expected records
(the format of lirs.fixed.vectors), replays it with hls/'s runner `lirs_hls`, built by `make -C hls` on
first use for the parameter set (with REMC = 1 the REMC build, LIRS_REMC=1), and returns the 36 record
words of every frame.
"""

import subprocess
from pathlib import Path

from .buildlock import build_lock
from .errors import LirsError
from .fixed.params import Params
from .fixed.vectors import replay

ROOT = Path(__file__).resolve().parents[2]
HLS_DIR = ROOT / "hls"


def build_dir(params):
    """The runner's folder: build/hls for the default parameters, build/hls/remc for them with REMC (the
    REMC build of `make -C hls csim`), a subfolder for any other set."""
    base = ROOT / "build" / "hls"
    if params == Params():
        return base
    if params == Params(REMC=1):
        return base / "remc"
    name = f"{params.MAX_W}x{params.MAX_H}-runs{params.MAX_RUNS}-lines{params.N_LINES}"
    if params.MAX_PARTS != Params().MAX_PARTS:
        name += f"-parts{params.MAX_PARTS}"
    return base / (name + ("-remc" if params.REMC else ""))


def _last_line(text, fallback):
    lines = text.strip().splitlines()
    return lines[-1] if lines else fallback


def runner(params=None):
    """Path of the lirs_hls runner for params, (re)built by make when its sources changed."""
    params = params or Params()
    out = build_dir(params)
    cmd = ["make", "-s", "-C", str(HLS_DIR), f"BUILD={out}", f"MAX_W={params.MAX_W}", f"MAX_H={params.MAX_H}",
           f"MAX_RUNS={params.MAX_RUNS}", f"N_LINES={params.N_LINES}", f"MAX_PARTS={params.MAX_PARTS}",
           f"REMC={params.REMC}"]
    try:
        with build_lock(out):
            done = subprocess.run(cmd, capture_output=True, text=True)
    except OSError as exc:
        raise LirsError(f"cannot run make to build the HLS runner: {exc.strerror}") from None
    if done.returncode:
        raise LirsError(f"building the HLS runner failed: {_last_line(done.stderr, 'make failed')}")
    return out / "lirs_hls"


def run_events(events, params=None):
    """Record words (and per-record extras) of every frame the events close, from the C simulation."""
    params = params or Params()
    return replay(runner(params), events, params, "HLS C simulation")
