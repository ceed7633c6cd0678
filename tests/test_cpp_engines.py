# SPDX-License-Identifier: Apache-2.0
"""The C++ engines against the golden model, record word for record word: the HLS core (hls/) in C
simulation and the RTL core (rtl/) verilated with sim/lirs_harness.cpp. Both read the same vector files
through hls/lirs_vectors.h. LIRS_SIM_LEVEL=full replays the full vector suite."""

import os
import re
import subprocess

import numpy as np
import pytest

from lirs import engine_hls, engine_rtl
from lirs.engines import run_events
from lirs.fixed.cases import fault_cases, frame_events, random_frames, suite
from lirs.fixed.core import frame_beats
from lirs.fixed.layout import RECORD_WORDS
from lirs.fixed.params import Params
from lirs.fixed.vectors import write_case


ENGINES = {"hls": engine_hls, "rtl": engine_rtl}
LEVEL = "full" if os.environ.get("LIRS_SIM_LEVEL") == "full" else "quick"


@pytest.fixture(scope="module", params=list(ENGINES))
def engine(request):
    return ENGINES[request.param]


@pytest.fixture(scope="module")
def runner(engine):
    return engine.runner(Params())


@pytest.fixture(scope="module")
def quick_suite(tmp_path_factory):
    """The vector suite (scenes, constrained-random frames, every fault) and its record counts."""
    folder = tmp_path_factory.mktemp("vectors")
    counts = {name: len(write_case(folder, name, events)) for name, events in suite(LEVEL).items()}
    return folder, counts


def check(runner, vec):
    return subprocess.run([str(runner), "--check", str(vec)], capture_output=True, text=True)


def test_quick_suite_is_bit_exact(runner, quick_suite):
    folder, counts = quick_suite
    assert any(n.startswith("scene_") for n in counts) and any(n.startswith("fault_") for n in counts)
    for name, count in counts.items():
        done = check(runner, folder / f"{name}.vec")
        assert done.returncode == 0, done.stderr
        assert f"{count} records checked, 0 mismatching" in done.stderr
        assert len(re.findall(rf"^record \d+( [0-9a-f]{{8}}){{{RECORD_WORDS}}}$", done.stdout, re.M)) == count


def test_check_names_the_mismatching_fields(runner, quick_suite, tmp_path):
    folder, _ = quick_suite
    (tmp_path / "fault_tiny_frames.beats").write_bytes((folder / "fault_tiny_frames.beats").read_bytes())
    lines = (folder / "fault_tiny_frames.vec").read_text().splitlines()
    k = next(i for i, line in enumerate(lines) if line.startswith("record 3 "))
    words = lines[k].split()
    words[2 + 5] = f"{int(words[2 + 5], 16) ^ 1:08x}"        # m10, low word
    words[2 + 28] = f"{int(words[2 + 28], 16) ^ 0x10:08x}"   # direction
    lines[k] = " ".join(words)
    (tmp_path / "fault_tiny_frames.vec").write_text("\n".join(lines) + "\n")
    done = check(runner, tmp_path / "fault_tiny_frames.vec")
    assert done.returncode == 1
    assert "record 3 differs in: m10 direction" in done.stderr

    (tmp_path / "fault_tiny_frames.vec").write_text("\n".join(lines[:k]) + "\n")
    done = check(runner, tmp_path / "fault_tiny_frames.vec")
    assert done.returncode == 1
    assert "4 records, expected 3" in done.stderr


def test_other_parameter_set_through_the_engine(engine):
    """Small frame and table limits (oversize and table_full in ordinary frames), three candidate lines,
    every fault, full-frame parts at the width limits, and register writes in the middle of a frame."""
    p = Params(MAX_W=64, MAX_H=48, MAX_RUNS=40, N_LINES=3)
    events = random_frames(3, 40, p, max_size=80)
    for case in fault_cases(p).values():
        events += case
    full = np.full((p.MAX_H, p.MAX_W), 255, np.uint8)
    events += frame_events(full)
    events += frame_events(np.where(np.indices(full.shape).sum(0) % 3 == 0, 255, 0).astype(np.uint8))
    d, u, l = frame_beats(np.tile(np.arange(0, 250, 10, dtype=np.uint8), (30, 1)))
    half = len(d) // 2
    events += [("write", "FRAME_H", 0), ("write", "THRESHOLD", 100), ("beats", d[:half], u[:half], l[:half]),
               ("write", "THRESHOLD", 30), ("write", "CTRL", 1), ("beats", d[half:], u[half:], l[half:])]
    events += frame_events(full[:20, :30])
    want, _ = run_events("fixed", events, p)
    assert len(want) > 40 + 24 + 4  # a record per part: more than the frames (random, faults, the four above)
    assert engine.run_events(events, p)[0] == want


def test_engines_measure_a_scene_alike(engine):
    """A four-part scene as one frame: every object field of the C++ engine equals the fixed model's."""
    from lirs.engines import measure_image
    from lirs.scene import random_scene, render

    gray, _ = render(random_scene(4, 640, 480, size_range=(100, 160), seed=5))
    want = measure_image(gray, engine="fixed")
    got = measure_image(gray, engine=engine.__name__.rsplit("_", 1)[1])
    assert len(want) == 4 and sum(o["rotation_deg"] is not None for o in want) >= 2
    for w, g in zip(want, got):
        assert {k: v for k, v in g.items() if k != "core"} == {k: v for k, v in w.items() if k != "core"}


def test_idle_clock_gate_changes_no_record_and_no_cycle(quick_suite):
    """The harness stops the post-frame stage's clock while the stage idles (rtl/lirs_core.v). The core
    clocked throughout, as synthesis builds it, gives the same records, latencies and cycle counts, also
    with a stalling record sink."""
    folder, counts = quick_suite
    exes = engine_rtl.runner(Params()), engine_rtl.runner(Params(), idle_gate=False)
    for name in counts:
        for stall in ("0", "40"):
            runs = [subprocess.run([str(exe), "--backpressure", stall, "--seed", "7", str(folder / f"{name}.vec")],
                                   capture_output=True, text=True) for exe in exes]
            assert [r.returncode for r in runs] == [0, 0], runs[0].stderr + runs[1].stderr
            assert runs[0].stdout == runs[1].stdout
            cycles = [re.search(r"records, \d+ beats in \d+ cycles \(\d+ input stalls\)", r.stderr)[0] for r in runs]
            assert cycles[0] == cycles[1]
            assert runs[0].stdout.count("latency") == counts[name]
