# SPDX-License-Identifier: Apache-2.0
"""The post-frame program (rtl/post/post_frame.lst) run by the Python machine of the engine, without RTL:
its records equal lirs.fixed's on every frame, and the compiler and machine agree with Python's integers
on random listings."""

import re

import numpy as np
import pytest

from lirs.fixed.cases import fault_cases, random_frames, scene_frames
from lirs.fixed.params import Params
from lirs.fixed.post import post_frame, unpack
from lirs.fixed.stream import FrameCtrl
from lirs.program import __main__ as program_main
from lirs.program import ports
from lirs.program.build import ports_vh, program, step_bound
from lirs.program.compiler import CompileError, Compiler
from lirs.program.machine import Machine, MachineError
from lirs.program.randprog import random_listing

PARAMS = [Params(), Params(16, 16, 2, 1), Params(64, 48, 40, 3), Params(100, 37, 8, 8),
          Params(4096, 4096, 65535, 8), Params(640, 480, 1024, 2)]


def frames(events, p):
    fc, out = FrameCtrl(p), []
    for ev in events:
        if ev[0] == "write":
            fc.write(ev[1], ev[2])
        elif ev[0] == "reset":
            fc.reset()
        else:
            out += fc.feed(*ev[1:])
    return out


def test_generated_rtl_is_current():
    assert program_main.main(["--check"]) == 0


@pytest.mark.parametrize("p", PARAMS, ids=lambda p: f"{p.MAX_W}x{p.MAX_H}-{p.MAX_RUNS}-{p.N_LINES}")
def test_records_equal_the_model(p):
    """Every field of every record, with the variables filled with noise before each frame (the RTL keeps
    the last frame's values, so the program may rely on none of them), within step_bound instructions."""
    events = random_frames(11, 60, p) + sum(fault_cases(p).values(), [])
    if p.MAX_W >= 200 and p.MAX_H >= 200:
        events += scene_frames("plate", (17.0, 200.5), (120,), 11) + scene_frames("key", (300.0,), (90,), 11)
    m = Machine(program(), poison=np.random.default_rng(11))
    fds = frames(events, p)
    for fd in fds:
        want = post_frame(fd, p)
        m.steps = 0
        got = m.run_frame(fd, p)
        assert m.steps <= step_bound(p.N_LINES), f"frame {fd.frame_id}: {m.steps} instructions"
        assert got == want.words, {k: (v, want.fields[k]) for k, v in unpack(got).items() if v != want.fields[k]}
        assert EVENT_ORDER.fullmatch(" ".join(m.events)), m.events
    assert len(fds) > 60


# the order rtl/formal/f_post_seq_free.v assumes: one descriptor, one bank and one record per frame
EVENT_ORDER = re.compile(r"take_frame free_descriptor( walk_overlap| walk_split)* release_table send_record")


def compile_text(src):
    first = Compiler(src)
    first.compile()
    return Compiler(src, consts=sorted(first.consts)).compile()


@pytest.mark.parametrize("seed", range(200))
def test_random_listing_equals_python(seed):
    """Every operator and builtin on signed and unsigned values of 1 to 56 bits (lirs.program.randprog)."""
    src, want = random_listing(np.random.default_rng(seed))
    m = Machine(compile_text(src), poison=np.random.default_rng(seed))
    m.run()
    assert {name: m.variable(name) for name in want} == want


@pytest.mark.parametrize("src, message", [
    ("def main():\n    x = 1\n", "undeclared variable x"),
    ("def main():\n    x: v(3) = 1\n", "a type is u(WIDTH) or s(WIDTH)"),
    ("def main():\n    x: u(3) = 1\n    y: u(3) = 1\n    x = x << y\n", "<< needs a constant count"),
    ("def main():\n    rec.nothing = 1\n", "no port rec.nothing"),
    ("def f():\n    return 1\n", "no routine main"),
])
def test_compiler_refuses(src, message):
    with pytest.raises(CompileError, match=re.escape(message)):
        compile_text(src)


def test_machine_checks_declared_widths():
    m = Machine(compile_text("def main():\n    take_frame()\n    x: u(4) = 15\n    x = x + 1\n    send_record()\n"))
    with pytest.raises(MachineError, match="main.x = 16 outside its declared width"):
        m.run()


def test_take_frame_loads_the_moments():
    """take_frame writes the descriptor's moments into the variables ports.TAKE_VARS (post_frame copies
    them limb by limb to consecutive addresses): the port map refuses them declared in another order."""
    def listing(names):
        return "".join(f"{v}: u(40)\n" for v in names) + "def main():\n    take_frame()\n    send_record()\n"
    m = Machine(compile_text(listing(ports.TAKE_VARS)))
    m.moments = {name: 1000 + 7 * i for i, name in enumerate(ports.MOMENTS)}
    m.run()
    assert [m.variable(v) for v in ports.TAKE_VARS] == [1000 + 7 * i for i in range(len(ports.MOMENTS))]
    swapped = list(ports.TAKE_VARS)
    swapped[1], swapped[2] = swapped[2], swapped[1]
    with pytest.raises(SystemExit, match="take_frame"):
        ports_vh(compile_text(listing(swapped)))


def test_machine_reads_the_descriptor_only_while_held():
    """post_frame reads the stream's descriptor ports directly, and the stream holds them only from
    take_frame to free_descriptor: a read after free_descriptor is an error."""
    src = "def main():\n    take_frame()\n    n: u(16) = desc.width\n    free_descriptor()\n{}    send_record()\n"
    m = Machine(compile_text(src.format("")))
    m.desc = {a: 7 for a in range(64)}
    m.run()
    m = Machine(compile_text(src.format("    n = desc.height\n")))
    m.desc = {a: 7 for a in range(64)}
    with pytest.raises(MachineError, match="outside take_frame .. free_descriptor"):
        m.run()
