# SPDX-License-Identifier: Apache-2.0
"""The post-frame engine as a Python machine: the compiled program, run instruction by instruction on a
register file of 16-bit limbs, with the table_walk unit (on the same register file) and the record buffer.

    m = Machine(program)
    records = m.run_frame(frame_data, params)     # the words of the frame's records

The machine executes exactly what the RTL engine executes (the instruction semantics of lirs.program.isa)
and checks, after every write, that each named variable holds a value inside its declared width: a value
that does not fit stops the run with the variable's name. table_walk is modelled by what it leaves in
the register file (walk_pass); the RTL leaves the same, limb for limb.
"""

import numpy as np

from . import isa, ports
from ..fixed.layout import FLAGS
from ..fixed.parts import part_label
from ..fixed.post import overlap as mirror_overlap

MASK = 0xFFFF
MAX_STEPS = 2_000_000                    # per record: a program that runs longer does not finish


class MachineError(Exception):
    pass


def to_int(limbs, signed):
    v = 0
    for i, x in enumerate(limbs):
        v |= x << (16 * i)
    if signed and limbs and limbs[-1] & 0x8000:
        v -= 1 << (16 * len(limbs))
    return v


def to_limbs(v, n):
    v &= (1 << (16 * n)) - 1
    return [(v >> (16 * i)) & MASK for i in range(n)]


def walk_pass(table, v, with_overlap):
    """table_walk's pass (SPEC 4.5) on the variables v (walk_*, the sums): the DDA q, r = divmod(K_y, D)
    starts at the first run's row and steps K_y+1 = K_y - (qc D + rc); every run adds its part on the side
    P (F > 0) to NP, XP2 = twice the x sum, YP, and its pixel on the line (F = 0) to NZ, XZ, YZ; with the
    overlap, the mirror count about (cx2, cy2) is added to overlap. q, r end at the last run's row."""
    y, a, b = (np.asarray(t, dtype=object) for t in table)
    out = dict(v)
    if with_overlap:
        out["overlap"] += mirror_overlap(table, v["walk_cx2"], v["walk_cy2"])
    d = v["walk_d"]
    k = v["walk_q"] * d + v["walk_r"] - (y - y[0]) * (v["walk_qc"] * d + v["walk_rc"])
    q = k // d
    r = k - q * d
    p_hi = np.minimum(b, q - (r == 0))
    n = np.maximum(p_hi - a + 1, 0)
    on = (r == 0) & (a <= q) & (q <= b)
    out.update(NP=v["NP"] + int(n.sum()), XP2=v["XP2"] + int(((a + p_hi) * n).sum()), YP=v["YP"] + int((y * n).sum()),
               NZ=v["NZ"] + int(on.sum()), XZ=v["XZ"] + int(q[on].sum()), YZ=v["YZ"] + int(y[on].sum()),
               walk_q=int(q[-1]), walk_r=int(r[-1]))
    return out


def descriptor_fields(fd, params):
    """What take_frame hands over for a closed frame (lirs.fixed.stream.FrameData): SPEC 3's results with
    runs_full set, N_LINES and the frame's latched registers."""
    flags = set(fd.flags) | ({"runs_full"} if len(fd.runs[0]) > params.MAX_RUNS else set())
    pages = {name: fd.regs[name.upper()] for name in ports.INPUTS["desc"] if name.upper() in fd.regs}
    return {"frame_id": fd.frame_id, "flags": sum(1 << FLAGS[f] for f in flags), "width": fd.width,
            "height": fd.height, "n_lines": params.N_LINES, "cent_w": params.CENT_W, **pages}


def part_counts(pd):
    """What label_parts hands over (pd: any PartData of the frame): part.*."""
    return {"parts": pd.count, "specks": pd.specks, "parts_dropped": pd.dropped}


def part_fields(pd):
    """What take_part loads into ports.PART_VARS for a kept part (None: the empty record's zeros)."""
    if pd is None:
        return dict.fromkeys(ports.PART_VARS, 0)
    xmin, xmax, ymin, ymax = pd.bbox()
    m = pd.moments()
    return {**{var: m[name] * (6 if var in ports.SIX else 1) for var, name in zip(ports.PART_VARS, ports.MOMENTS)},
            "xmin": xmin, "xmax": xmax, "ymin": ymin,
            "ymax": ymax, "n_runs": len(pd.runs[0]), "cut": int(pd.cut)}


class Machine:
    def __init__(self, program, check_widths=True, poison=None):
        self.prog = program
        self.poison = poison                 # a numpy Generator: fill the variables with noise per frame
        self.code = [isa.decode(w, program.addr_w) for w in program.words]
        self.check = check_widths
        # the named variables by address, for the width check after a write
        self.owner = {}
        for name, loc in program.symbols.items():
            for i in range(loc.limbs):
                self.owner[loc.addr + i] = (name, loc)
        self.reset()

    def reset(self):
        self.trace = None                    # a list: every register-file write (pc, address, limb)
        self.step_hook = None                # called with the event before each table_walk pass
        self.desc, self.labels, self.parts, self.table = {}, {}, [], ((), (), ())
        self.regs = list(self.prog.regs_init)
        self.pc, self.n_flag, self.z_flag, self.idx, self.stack = 0, 0, 0, 0, []
        self.steps = 0

    # ------------------------------------------------------------------ operands
    def addr(self, base, x):
        return base + (self.idx if x else 0)

    def value(self, base, n, signed, x):
        a = self.addr(base, x)
        return to_int(self.regs[a:a + n], signed)

    def write(self, a, n, v):
        self.regs[a:a + n] = to_limbs(v, n)
        if self.trace is not None:
            self.trace += [(self.pc, a + i, limb) for i, limb in enumerate(self.regs[a:a + n])]
        if self.check:                       # every variable this write completes
            for name in {self.owner[i][0] for i in range(a, a + n) if i in self.owner}:
                loc = self.prog.symbols[name]
                if not (a <= loc.addr and loc.addr + loc.limbs <= a + n):
                    continue
                val = to_int(self.regs[loc.addr:loc.addr + loc.limbs], loc.ty.signed)
                if not loc.ty.lo <= val <= loc.ty.hi:
                    raise MachineError(f"{name} = {val} outside its declared width (pc {self.pc})")

    def flags(self, v, n):
        v &= (1 << (16 * n)) - 1
        self.z_flag = int(v == 0)
        self.n_flag = (v >> (16 * n - 1)) & 1

    # ------------------------------------------------------------------ one frame
    def run_frame(self, fd, params):
        """Run the program on one closed frame (lirs.fixed.stream.FrameData); the words of its records.
        part_label is the model's (its RTL twin is tested against it in sim/test_part_label.py)."""
        pds = part_label(fd, params)
        self.desc = self.descriptor(descriptor_fields(fd, params))
        self.labels = self.descriptor(part_counts(pds[0]), "part")
        self.kept = [pd for pd in pds if pd.count]
        return self.run(MAX_STEPS * len(pds))

    def run(self, max_steps=MAX_STEPS):
        """Run one call of main, a frame; the words of every record it sends."""
        self.records = []
        self.record = self.buffer()
        self.events = []
        self.pc, self.stack, self.held, self.labelled = 0, [], False, False
        if self.poison is not None:          # the hardware keeps the last frame's values: rely on none
            noise = self.poison.integers(0, 1 << 16, len(self.regs))
            self.regs = [r if i in self.prog.constants else int(noise[i]) for i, r in enumerate(self.regs)]
        for _ in range(max_steps):
            self.step(self.code[self.pc])
            self.steps += 1
            if self.pc == 1:                 # main returned (address 0 calls it)
                return self.records
        raise MachineError("program does not finish")

    def buffer(self):
        """A record buffer as the last record but one left it: a record must write every field."""
        if self.poison is None:
            return [0] * ports.REC_HALVES
        return [int(v) for v in self.poison.integers(0, 1 << 16, ports.REC_HALVES)]

    def variable(self, name):
        loc = self.prog.symbols[name]
        return to_int(self.regs[loc.addr:loc.addr + loc.limbs], loc.ty.signed)

    @staticmethod
    def descriptor(vals, space="desc"):
        """The input-port limbs of a space's fields (descriptor_fields, part_counts)."""
        limbs = {}
        for name, (addr, n, _, _) in ports.INPUTS[space].items():
            if name not in vals:                 # a register of an option the core is built without
                continue
            for i, v in enumerate(to_limbs(vals[name], n)):
                limbs[addr + i] = v
        return limbs

    def take_part(self):
        """take_part: the next kept part's fields into their variables (those the program declares), its
        runs for the walks."""
        pd = self.parts.pop(0) if self.parts else None
        for name, value in part_fields(pd).items():
            if name in self.prog.symbols:
                self.set_variable(name, value)
        self.table = pd.runs if pd is not None else ((), (), ())
        self.next_run = 0

    def take_run(self):
        """take_run: the part's next run, or run_more = 0 after its last (the next call starts over)."""
        more = self.next_run < len(self.table[0])
        if more:
            for name, t in zip(ports.RUN_VARS, self.table):
                self.set_variable(name, int(t[self.next_run]))
        self.set_variable("run_more", int(more))
        self.next_run = self.next_run + 1 if more else 0

    def port_in(self, addr):
        if addr in self.labels:              # post_frame's own registers, from label_parts on
            if not self.labelled:
                raise MachineError(f"IN from port {addr} before label_parts (pc {self.pc})")
            return self.labels[addr]
        if not self.held:                    # post_frame reads the stream's descriptor, held until freed
            raise MachineError(f"IN from port {addr} outside take_frame .. free_descriptor (pc {self.pc})")
        if addr not in self.desc:
            raise MachineError(f"IN from unmapped port {addr}")
        return self.desc[addr]

    def port_out(self, addr, limb):
        if not ports.REC_BASE <= addr < ports.REC_BASE + ports.REC_HALVES:
            raise MachineError(f"OUT to unmapped port {addr}")
        self.record[addr - ports.REC_BASE] = limb

    def set_variable(self, name, value):
        loc = self.prog.symbols[name]
        self.write(loc.addr, loc.limbs, value)

    def step(self, ins):
        op, nxt = ins.op, self.pc + 1
        if op in isa.ALU_OPS:
            a = self.value(ins.a, ins.na, ins.sa, ins.xa)
            b = self.value(ins.b, ins.nb, ins.sb, 0)
            if op == "SHIFT":
                s = b if ins.rs else ins.b
                r = a >> s if s >= 0 else a << -s
            elif op == "BITLEN":
                r = (a & ((1 << (16 * ins.na)) - 1)).bit_length()
            else:
                r = {"ADD": a + b, "SUB": a - b, "CMP": a - b, "AND": a & b, "OR": a | b, "MUL": a * b}[op]
            self.flags(r, ins.n)
            if op != "CMP":
                self.write(ins.d, ins.n, r)
        elif op == "IN":
            self.write(ins.d, ins.n, to_int([self.port_in(ins.a + j) for j in range(ins.n)], False))
        elif op == "OUT":
            v = to_limbs(self.value(ins.a, ins.na, ins.sa, ins.xa), ins.n)
            for j in range(ins.n):
                self.port_out(ins.d + j, v[j])
        elif op == "IDX":
            self.idx = self.value(ins.a, ins.na, 0, ins.xa) & ((1 << self.prog.addr_w) - 1)
        elif op == "BR":
            c = isa.CONDS[ins.n]
            n, z = self.n_flag, self.z_flag
            take = {"always": True, "lt": n, "ge": not n, "eq": z, "ne": not z, "le": n or z,
                    "gt": not n and not z}[c]
            if take:
                nxt = ins.d
        elif op == "CALL":
            if len(self.stack) == isa.CALL_DEPTH:
                raise MachineError("call stack overflow")
            self.stack.append(nxt)
            nxt = ins.d
        elif op == "RET":
            nxt = self.stack.pop()
        elif op == "EV":
            ev = isa.EVENTS[ins.a]
            self.events.append(ev)
            if ev in ("take_frame", "free_descriptor"):
                self.held = ev == "take_frame"
            if ev == "label_parts":
                self.labelled = True
                self.parts = list(self.kept)
            if ev == "take_part":
                self.take_part()
            if ev == "take_run":
                self.take_run()
            if ev == "send_record":
                self.records.append([self.record[2 * i] | self.record[2 * i + 1] << 16
                                     for i in range(ports.REC_HALVES // 2)])
                self.record = self.buffer()
            if ev in ("walk_overlap", "walk_split"):
                if self.step_hook:
                    self.step_hook(ev)
                v = {name: self.variable(name) for name in ports.WALK_VARS}
                for name, value in walk_pass(self.table, v, ev == "walk_overlap").items():
                    self.set_variable(name, value)
        self.pc = nxt

