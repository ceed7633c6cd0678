# SPDX-License-Identifier: Apache-2.0
"""REMC (SPEC 4.10) in the cores built with it (hls/: LIRS_REMC=1, hls/lirs_remc.cpp; rtl/: REMC=1, the
post-frame program's REMC routines): the REMC vector suite in C simulation and through the Verilator
harness, record word for record word, and the hls and rtl engines with --remc beside the fixed model."""

import re
import subprocess

import numpy as np
import pytest

from lirs import engine_hls, engine_rtl, engines, remc
from lirs.config import LirsConfig
from lirs.fixed.cases import frame_events, parts_frames, remc_camera, remc_identity_regs, suite
from lirs.fixed.layout import FLAGS, RECORD_WORDS
from lirs.fixed.params import Params
from lirs.fixed.post import unpack
from lirs.fixed.vectors import write_case
from lirs.scene import Placement, Scene, render

REMC = Params(REMC=1)
CORES = {"hls": engine_hls, "rtl": engine_rtl}


@pytest.fixture(scope="module")
def remc_suite(tmp_path_factory):
    """The REMC suite (`lirs vectors --suite remc`) and its record counts."""
    folder = tmp_path_factory.mktemp("remc-vectors")
    counts = {name: len(write_case(folder, name, events, REMC)) for name, events in suite("remc").items()}
    return folder, counts


@pytest.fixture(scope="module", params=sorted(CORES))
def core(request):
    """The engine module of a core and its REMC build's runner."""
    return CORES[request.param], CORES[request.param].runner(REMC)


def check(exe, vec):
    return subprocess.run([str(exe), "--check", str(vec)], capture_output=True, text=True)


def test_remc_suite_is_bit_exact(core, remc_suite):
    _, runner = core
    folder, counts = remc_suite
    assert {"remc_identity", "remc_mild", "remc_tilt8", "remc_tilt12", "remc_tilt15", "remc_switch",
            "remc_sizes", "remc_range", "remc_extreme"} <= set(counts)
    for name, count in counts.items():
        done = check(runner, folder / f"{name}.vec")
        assert done.returncode == 0, done.stderr
        assert f"{count} records checked, 0 mismatching" in done.stderr
        assert len(re.findall(rf"^record \d+( [0-9a-f]{{8}}){{{RECORD_WORDS}}}$", done.stdout, re.M)) == count
    # the suite reaches what it is for: corrected parts, and parts beyond the range flagged
    flags = [unpack([int(w, 16) for w in line.split()[2:]])["flags"]
             for name in counts for line in (folder / f"{name}.vec").read_text().splitlines()
             if line.startswith("record ")]
    assert sum(f >> FLAGS["remc_range"] & 1 for f in flags) >= 5


def test_builds_refuse_the_other_builds_cases(core, remc_suite, tmp_path):
    engine, runner = core
    folder, _ = remc_suite
    done = check(engine.runner(Params()), folder / "remc_tilt8.vec")
    assert done.returncode == 2 and "a case for a core with REMC = 1, but this build has no REMC" in done.stderr
    write_case(tmp_path, "plain", parts_frames(5, 2))
    done = check(runner, tmp_path / "plain.vec")
    assert done.returncode == 2 and "a case for a core with REMC = 0, but this build has REMC" in done.stderr


@pytest.mark.parametrize("engine", sorted(CORES))
def test_identity_and_no_remc_build_change_nothing(engine):
    """The identity in the REMC build, and REMC registers written to the build without them (unmapped
    offsets), give the records of the core without REMC."""
    run = CORES[engine].run_events
    pose, a = remc_camera((8.0, 8.0))
    tilt = engines.remc_registers(a, (300, 200), 160, 160)
    frames = parts_frames(11, 6, max_size=160)
    want, _ = engines.run_events("fixed", frames, Params())
    ident = [("write", k, v) for k, v in remc_identity_regs().items()]
    assert run(ident + frames, REMC)[0] == want
    assert run([("write", k, v) for k, v in tilt.items()] + frames, Params())[0] == want
    corrected = run([("write", k, v) for k, v in tilt.items()] + frames, REMC)[0]
    assert corrected == engines.run_events("fixed", [("write", k, v) for k, v in tilt.items()] + frames, REMC)[0]
    assert corrected != want


@pytest.mark.parametrize("engine,tilt", [("hls", (12.0, -6.0)), ("hls", (15.0, 15.0)), ("rtl", (15.0, 15.0))])
def test_engine_with_remc_is_the_fixed_model(engine, tilt):
    """`lirs measure --engine hls|rtl --remc`: every object field equals --engine fixed's, for the image as
    one frame (several parts) and part by part (--roi)."""
    pose, a = remc_camera(tilt)
    a = remc.from_registers(remc.to_registers(a, pose.width, pose.height))
    rng = np.random.default_rng(int(tilt[0]))
    parts = [Placement(name, float(x), float(y), float(rng.uniform(0, 360)), size)
             for name, x, y, size in (("plate", -40, -25, 30.0), ("key", 35, -20, 25.0), ("tee", -5, 30, 35.0))]
    img, _ = render(Scene(pose.width, pose.height, parts, camera=pose, blur_sigma=0.7, noise_sigma=2.0))
    for roi in (False, True):
        want = engines.measure_image(img, LirsConfig(), "fixed", roi=roi, remc=a)
        got = engines.measure_image(img, LirsConfig(), engine, roi=roi, remc=a)
        assert len(want) == 3 and sum(o["rotation_deg"] is not None for o in want) >= 2
        assert [{k: v for k, v in o.items() if k != "core"} for o in got] == \
               [{k: v for k, v in o.items() if k != "core"} for o in want]
