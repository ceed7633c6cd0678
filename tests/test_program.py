# SPDX-License-Identifier: Apache-2.0
"""The post-frame program (rtl/post/post_frame.lst) run by the Python machine of the engine, without RTL:
its records equal lirs.fixed's on every frame, and the compiler and machine agree with Python's integers
on random listings."""

import re

import numpy as np
import pytest

from lirs.fixed import remc as fixed_remc
from lirs.fixed.cases import (fault_cases, frame_events, parts_frames, random_frames, random_remc, scene_frames,
                              with_remc)
from lirs.fixed.layout import FLAGS
from lirs.fixed.core import frame_beats
from lirs.fixed.params import Params
from lirs.fixed.parts import part_label
from lirs.fixed.post import post_frame, unpack
from lirs.fixed.stream import FrameCtrl
from lirs.program import __main__ as program_main
from lirs.program import ports
from lirs.program.build import ports_vh, program, step_bound
from lirs.program.compiler import CompileError, Compiler
from lirs.program.machine import Machine, MachineError, part_fields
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
    """Every field of every record, with the variables and the record buffer filled with noise before
    each frame and record (the RTL keeps the last values, so the program may rely on none of them), within
    step_bound instructions a record."""
    events = random_frames(11, 60, p) + parts_frames(12, 20, p) + sum(fault_cases(p).values(), [])
    if p.MAX_W >= 200 and p.MAX_H >= 200:
        events += scene_frames("plate", (17.0, 200.5), (120,), 11) + scene_frames("key", (300.0,), (90,), 11)
    m = Machine(program(), poison=np.random.default_rng(11))
    fds = frames(events, p)
    records = 0
    for fd in fds:
        want = [post_frame(pd, p) for pd in part_label(fd, p)]
        m.steps = 0
        got = m.run_frame(fd, p)
        assert m.steps <= step_bound(p.N_LINES) * len(want), f"frame {fd.frame_id}: {m.steps} instructions"
        assert len(got) == len(want), f"frame {fd.frame_id}"
        for g, w in zip(got, want):
            assert g == w.words, {k: (v, w.fields[k]) for k, v in unpack(g).items() if v != w.fields[k]}
        assert EVENT_ORDER.fullmatch(" ".join(m.events)), m.events
        records += len(got)
    assert len(fds) > 80 and records >= len(fds) + (len(fds) // 4 if p.MAX_RUNS >= 40 else 0)


# the order of a frame's events: one descriptor, a record per kept part (or one), one bank
EVENT_ORDER = re.compile(r"take_frame free_descriptor label_parts( take_part( walk_overlap| walk_split)*"
                         r" send_record)+ release_table")
# with REMC, take_run passes over the part's runs: one for its moments, one per candidate line
REMC_EVENT_ORDER = re.compile(r"take_frame free_descriptor label_parts( take_part( take_run)*"
                              r"( walk_overlap| walk_split| take_run)* send_record)+ release_table")


@pytest.mark.parametrize("p", [Params(REMC=1), Params(64, 48, 40, 3, REMC=1), Params(4096, 4096, 65535, 8, REMC=1)],
                         ids=lambda p: f"{p.MAX_W}x{p.MAX_H}-{p.MAX_RUNS}-{p.N_LINES}")
def test_remc_records_equal_the_model(p):
    """The REMC build's program (SPEC 4.10) against lirs.fixed: every field of every record, random
    matrices changed between frames, the identity (REMC off), parts beyond the correction's range, several
    parts a frame and the faults; the instructions within step_bound."""
    rng = np.random.default_rng(5)
    events = random_frames(21, 30, p) + parts_frames(22, 10, p) + sum(fault_cases(p).values(), [])
    if p.MAX_W >= 400 and p.MAX_H >= 300:
        events += scene_frames("plate", (17.0, 200.5), (60, 240), 11) + scene_frames("key", (300.0,), (150,), 11)
    events = with_remc(events, rng)
    if p.MAX_W >= 400:                      # |e| > 1/8 over a large part: measured uncorrected
        img = np.zeros((300, 400), np.uint8)
        img[20:280, 30:370] = 200
        events += frame_events(img, random_remc(np.random.default_rng(0), 400, 300)
                               | {"REMC_A31": int(1.8e-3 * 2 ** fixed_remc.PERSP_FRAC)})
    m = Machine(program(remc=1), poison=np.random.default_rng(5))
    flagged = corrected = 0
    for fd in frames(events, p):
        pds = part_label(fd, p)
        want = [post_frame(pd, p) for pd in pds]
        m.steps = 0
        got = m.run_frame(fd, p)
        assert m.steps <= sum(step_bound(p.N_LINES, len(pd.runs[0])) for pd in pds), f"frame {fd.frame_id}"
        assert len(got) == len(want), f"frame {fd.frame_id}"
        for g, w in zip(got, want):
            assert g == w.words, {k: (v, w.fields[k]) for k, v in unpack(g).items() if v != w.fields[k]}
            flagged += bool(w.fields["flags"] >> FLAGS["remc_range"] & 1)
            corrected += w.inter.get("remc") is not None
        assert REMC_EVENT_ORDER.fullmatch(" ".join(m.events)), m.events
    assert corrected >= 30 and (flagged >= 1 or p.MAX_W < 400)


def compile_text(src, **options):
    first = Compiler(src, options=options)
    first.compile()
    return Compiler(src, consts=sorted(first.consts), options=options).compile()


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


OPTION_LISTING = """if REMC:
    y: u(8)
    def f():
        return 5
x: u(8)
def main():
    take_frame()
    x = 1
    if REMC and y == 0:
        x = f()
    elif not REMC or x == 9:
        x = 2
    if REMC == 1:
        x = x + 10
    send_record()
"""


@pytest.mark.parametrize("remc, x", [(0, 2), (1, 15)])
def test_build_options_leave_out_what_the_build_does_not_take(remc, x):
    """`if REMC:` at module level and in routines, `REMC and ...`, `not REMC or ...`, `REMC == 1`: the
    build without REMC compiles without REMC's declarations and routines, and each build runs its branches."""
    prog = compile_text(OPTION_LISTING, REMC=remc)
    assert ("y" in prog.symbols) == bool(remc) and ("routine_f" in prog.labels) == bool(remc)
    m = Machine(prog)
    m.run()
    assert m.variable("x") == x
    with pytest.raises(CompileError, match="unknown build options"):
        compile_text(OPTION_LISTING, REMX=1)


def test_machine_checks_declared_widths():
    m = Machine(compile_text("def main():\n    take_frame()\n    x: u(4) = 15\n    x = x + 1\n    send_record()\n"))
    with pytest.raises(MachineError, match="main.x = 16 outside its declared width"):
        m.run()


def test_take_part_loads_each_part_then_zeros():
    """take_part writes the next kept part's moments, box, run count and cut flag into the variables
    ports.PART_VARS, and zeros once no part is left; the port map exports their addresses."""
    img = np.zeros((30, 40), np.uint8)
    img[2:9, 3:12] = img[12:20, 20:38] = img[22:29, 1:6] = 200
    fc = FrameCtrl(Params())
    fc.write("FRAME_H", 30)
    (fd,) = fc.feed(*frame_beats(img))
    pds = part_label(fd, Params())
    assert len(pds) == 3
    class Recording(Machine):
        def take_part(self):
            super().take_part()
            self.seen.append({v: self.variable(v) for v in ports.PART_VARS})

    src = "".join(f"{v}: u(64)\n" for v in ports.PART_VARS)
    src += "def main():\n    take_frame()\n    free_descriptor()\n    label_parts()\n"
    src += "    take_part()\n    send_record()\n" * (len(pds) + 1)
    m = Recording(compile_text(src))
    m.kept, m.seen = list(pds), []
    assert len(m.run()) == len(pds) + 1
    assert m.seen == [part_fields(pd) for pd in pds] + [dict.fromkeys(ports.PART_VARS, 0)]
    vh = ports_vh(program(), program(remc=1))
    assert all(f"V_{v.upper()} = {program().symbols[v].addr}," in vh for v in ports.PART_VARS)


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
