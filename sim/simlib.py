# SPDX-License-Identifier: Apache-2.0
"""Build and run one cocotb testbench under Verilator from pytest (cocotb 2.x Python runner).

Each sim/test_<module>.py holds the cocotb tests of one RTL module and a pytest function that calls
run(); pytest parametrizes over the module's parameters. LIRS_SIM_LEVEL=quick|full scales the
randomised tests (make test runs quick, make sim full); LIRS_WAVES=1 dumps FST waveforms.
"""

import os
from pathlib import Path

from cocotb_tools.runner import get_runner

from lirs.engine_rtl import MAKEFLAGS

SIM = Path(__file__).resolve().parent
REPO = SIM.parent
RTL = REPO / "rtl"
BUILD = REPO / "build" / "sim"


def level():
    """'quick' (make test) or 'full' (make sim)."""
    return os.environ.get("LIRS_SIM_LEVEL", "quick")


def run(toplevel, sources, parameters=None, test_module=None, extra_env=None, tag=None):
    """Verilate `sources` (names under rtl/) with `toplevel` and run the cocotb tests of `test_module`."""
    parameters = dict(parameters or {})
    waves = os.environ.get("LIRS_WAVES") == "1"
    name = tag or "_".join([toplevel] + [f"{k}{v}" for k, v in sorted(parameters.items())])
    build_dir = BUILD / name
    runner = get_runner("verilator")
    os.environ["MAKEFLAGS"] = MAKEFLAGS          # the runner's make of the verilated model reads it
    runner.build(
        sources=[RTL / s for s in sources],
        includes=[RTL, RTL / "post"],
        hdl_toplevel=toplevel,
        parameters=parameters,
        build_dir=build_dir,
        build_args=["-Wall", "-Wno-DECLFILENAME"] + (["--trace-fst", "--trace-structs"] if waves else []),
        waves=waves,
    )
    env = {"LIRS_SIM_LEVEL": level()}
    env.update({f"PARAM_{k}": str(v) for k, v in parameters.items()})
    env.update(extra_env or {})
    runner.test(
        hdl_toplevel=toplevel,
        test_module=test_module or f"test_{toplevel}",
        test_dir=SIM,
        build_dir=build_dir,
        extra_env=env,
        waves=waves,
        results_xml=str(build_dir / "results.xml"),
    )
