# SPDX-License-Identifier: Apache-2.0
"""Compile a program listing (rtl/post/post_frame.lst) into instructions of the post-frame engine.

The listing is a small subset of Python syntax, read with the `ast` module and never run as Python:

    NAME = <constant expression>          a constant (module level)
    NAME: u(W)  /  NAME: s(W)             a variable of W bits, unsigned or signed (module level: global)
    def f(a: s(W), ...):                  a routine; variables declared in it are its own
        x: u(W) = <expr>                  a declaration with its first value
        x = <expr>; x, y = g(...); x |= <expr>
        rec.FIELD = <expr>; walk.PARAM = <expr>       output ports (isa OUT)
        ... desc.FIELD, walk.RESULT ...                input ports (isa IN)
        if / elif / else, while, for i in range(a, b), break, return a, b
    if OPTION: ... else: ...              a build option (compiler.OPTIONS), also at module level: the
                                          branch the build does not take is left out, its declarations too
        take_frame() and the other EVENTS    events
    expressions: + - * >> << & | (a constant shift count, or `y >> i` by a variable), unary -,
    comparisons with and / or / not, abs, min, max, bitlen, shift(v, k) (SPEC 5: v >> k, or v << -k
    when k < 0), TABLE[i] of a constant table, calls of routines.

Every intermediate value gets a type from interval arithmetic on the declared types, hence a limb
count that holds it exactly; assignments keep the destination's declared width, which the machine
(lirs.program.machine) checks at run time. All storage is static: routines are not reentrant.
"""

import ast
from dataclasses import dataclass, field

from . import isa, ports
from ..fixed.layout import FLAGS
from ..fixed import remc
from ..fixed.params import ATAN_Z, CONSTANTS, CORDIC_KQ, LARGEST, Params

BUILTIN_TABLES = {"ATAN_Z": ATAN_Z}
# the core's build options (lirs.fixed.params.Params) a listing may test in `if` at compile time
OPTIONS = {"REMC": 0}


class CompileError(Exception):
    pass


@dataclass(frozen=True)
class Ty:
    """A set of integer values [lo, hi]; its storage is the smallest two's complement (signed when
    lo < 0) or unsigned number of bits."""
    lo: int
    hi: int

    @property
    def signed(self):
        return self.lo < 0

    @property
    def bits(self):
        if self.lo >= 0:
            return max(1, self.hi.bit_length())
        return max((-self.lo - 1).bit_length(), self.hi.bit_length()) + 1

    @property
    def limbs(self):
        return max(1, -(-self.bits // isa.LIMB))

    def hull(self, other):
        return Ty(min(self.lo, other.lo), max(self.hi, other.hi))


def declared(kind, width):
    return Ty(0, (1 << width) - 1) if kind == "u" else Ty(-(1 << (width - 1)), (1 << (width - 1)) - 1)


def spec_shift(v, k):
    return v >> k if k >= 0 else v << -k


BOOL = Ty(0, 1)


@dataclass
class Loc:
    """A register-file operand: base address, limbs, type; indexed by the idx register when x."""
    addr: int
    ty: Ty
    limbs: int
    x: int = 0
    name: str = ""


@dataclass
class Routine:
    name: str
    node: ast.FunctionDef
    params: list = field(default_factory=list)
    vars: dict = field(default_factory=dict)
    results: list = field(default_factory=list)      # Loc per returned value
    label: str = ""


@dataclass
class Program:
    instrs: list                 # isa.Instr
    words: list                  # encoded
    regs_init: list              # register file image (constants; 0 elsewhere)
    symbols: dict                # "routine.var" / "var" -> Loc (for the machine's width checks)
    labels: dict
    constants: frozenset         # addresses of constants and tables (never written)
    addr_w: int = isa.ADDR_W     # bits of an address (isa.fields)


class Compiler:
    def __init__(self, source, filename="<listing>", consts=(), tables=(), options=None):
        self.filename = filename
        self.tree = ast.parse(source, filename)
        if set(options or {}) - set(OPTIONS):
            raise CompileError(f"unknown build options {sorted(set(options) - set(OPTIONS))}")
        p = Params(**LARGEST)
        self.env = {**CONSTANTS, **p.widths(), "CORDIC_KQ": CORDIC_KQ,
                    **{f"F_{n.upper()}": 1 << b for n, b in FLAGS.items()}, **dict(OPTIONS, **(options or {})),
                    **remc.widths(p), **{k: getattr(remc, k) for k in remc.CONSTANTS}}
        self.addr_w = isa.REMC_ADDR_W if self.env["REMC"] else isa.ADDR_W
        self.top = 0                          # register-file allocation pointer
        self.regs_init = []
        self.consts = {}                      # (value) -> Loc
        self.tables = {}
        self.globals = {}
        self.routines = {}
        self.symbols = {}
        self.code = []                        # isa.Instr or ("label", name)
        self.nlabel = 0
        self.routine = None
        self.loops = []                       # break labels
        self.temp_top = self.temp_max = 0
        self.node = None
        self.temp_base = 0
        self.first = (consts, tables)         # after the globals, before the routines' variables and temps

    # ------------------------------------------------------------------ helpers
    def error(self, node, msg):
        raise CompileError(f"{self.filename}:{getattr(node, 'lineno', '?')}: {msg}")

    def alloc(self, limbs, init=None):
        addr = self.top
        self.top += limbs
        if self.top > 1 << self.addr_w:
            raise CompileError("register file full")
        vals = init or [0] * limbs
        self.regs_init += vals
        return addr

    def const(self, value):
        if value not in self.consts:
            ty = Ty(value, value)
            raw = value & ((1 << (16 * ty.limbs)) - 1)
            self.consts[value] = Loc(self.alloc(ty.limbs, [(raw >> (16 * i)) & 0xFFFF for i in range(ty.limbs)]),
                                     ty, ty.limbs, name=str(value))
        return self.consts[value]

    def table(self, name):
        if name not in self.tables:
            vals = BUILTIN_TABLES[name]
            ty = Ty(min(vals), max(vals))
            init = []
            for v in vals:
                raw = v & ((1 << (16 * ty.limbs)) - 1)
                init += [(raw >> (16 * i)) & 0xFFFF for i in range(ty.limbs)]
            self.tables[name] = (self.alloc(len(init), init), ty, len(vals))
        return self.tables[name]

    def label(self, hint):
        self.nlabel += 1
        return f"{hint}_{self.nlabel}"

    def place(self, label):
        self.code.append(("label", label))

    def emit(self, op, node=None, **kw):
        """Append an instruction; only its A operand can be indexed (a table lookup)."""
        note = ""
        if node is not None and hasattr(node, "lineno"):
            note = f"{self.routine.name if self.routine else ''}:{node.lineno}"
        self.code.append(isa.Instr(op, note=note, **kw))

    def temp(self, ty):
        if ty.limbs > isa.MAX_LIMBS:
            self.error(self.node, f"intermediate of {ty.bits} bits exceeds {isa.MAX_LIMBS} limbs")
        loc = Loc(self.temp_base + self.temp_top, ty, ty.limbs)
        self.temp_top += ty.limbs
        self.temp_max = max(self.temp_max, self.temp_top)
        return loc

    def cexpr(self, node):
        """Value of a constant expression, or None."""
        try:
            return self.const_eval(node)
        except (KeyError, TypeError, CompileError):
            return None

    def static(self, node):
        """The truth of a condition the build decides (True, False), or None: `REMC and x` is False
        without REMC whatever x is."""
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Not):
            v = self.static(node.operand)
            return None if v is None else not v
        if isinstance(node, ast.BoolOp):
            vals = [self.static(v) for v in node.values]
            stop = not isinstance(node.op, ast.And)          # and: one False decides; or: one True
            if stop in vals:
                return stop
            return (not stop) if all(v is not None for v in vals) else None
        if isinstance(node, ast.Compare) and len(node.ops) == 1:
            a, b = self.cexpr(node.left), self.cexpr(node.comparators[0])
            if a is not None and b is not None:
                return {ast.Lt: a < b, ast.LtE: a <= b, ast.Gt: a > b, ast.GtE: a >= b, ast.Eq: a == b,
                        ast.NotEq: a != b}[type(node.ops[0])]
        c = self.cexpr(node)
        return None if c is None else bool(c)

    def const_eval(self, node):
        if isinstance(node, ast.Constant) and isinstance(node.value, int) and not isinstance(node.value, bool):
            return node.value
        if isinstance(node, ast.Name):
            return self.env[node.id]
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            return -self.const_eval(node.operand)
        if isinstance(node, ast.BinOp):
            a, b = self.const_eval(node.left), self.const_eval(node.right)
            ops = {ast.Add: lambda: a + b, ast.Sub: lambda: a - b, ast.Mult: lambda: a * b,
                   ast.LShift: lambda: a << b, ast.RShift: lambda: a >> b, ast.BitAnd: lambda: a & b,
                   ast.BitOr: lambda: a | b, ast.FloorDiv: lambda: a // b}
            if type(node.op) in ops:
                return ops[type(node.op)]()
        raise TypeError

    def lookup(self, node, name):
        if self.routine and name in self.routine.vars:
            return self.routine.vars[name]
        if name in self.globals:
            return self.globals[name]
        self.error(node, f"undeclared variable {name}")

    def type_annotation(self, node):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in ("u", "s")
                and len(node.args) == 1):
            return declared(node.func.id, self.const_eval(node.args[0]))
        self.error(node, "a type is u(WIDTH) or s(WIDTH)")

    def port(self, node, spaces):
        if not (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in spaces):
            return None
        fields = spaces[node.value.id]
        if node.attr not in fields:
            self.error(node, f"no port {node.value.id}.{node.attr}")
        addr, limbs, width, signed = fields[node.attr]
        return addr, limbs, declared("s" if signed else "u", width)

    # ------------------------------------------------------------------ types of expressions
    def type_of(self, node):
        c = self.cexpr(node)
        if c is not None:
            return Ty(c, c)
        if isinstance(node, ast.Name):
            return self.lookup(node, node.id).ty
        if isinstance(node, ast.Attribute):
            p = self.port(node, ports.INPUTS)
            if p is None:
                self.error(node, "not an input port")
            return p[2]
        if isinstance(node, ast.Subscript):
            return self.table(node.value.id)[1]
        if isinstance(node, ast.UnaryOp):
            if isinstance(node.op, ast.USub):
                t = self.type_of(node.operand)
                return Ty(-t.hi, -t.lo)
            return BOOL
        if isinstance(node, (ast.Compare, ast.BoolOp)):
            return BOOL
        if isinstance(node, ast.BinOp):
            a, b = self.type_of(node.left), self.type_of(node.right)
            op = type(node.op)
            if op is ast.Add:
                return Ty(a.lo + b.lo, a.hi + b.hi)
            if op is ast.Sub:
                return Ty(a.lo - b.hi, a.hi - b.lo)
            if op is ast.Mult:
                ps = [a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi]
                return Ty(min(ps), max(ps))
            if op in (ast.RShift, ast.LShift):
                ks = [b.lo, b.hi] if op is ast.RShift else [-b.hi, -b.lo]
                vs = [spec_shift(v, k) for v in (a.lo, a.hi) for k in ks]
                return Ty(min(vs), max(vs))
            if op in (ast.BitAnd, ast.BitOr):
                if op is ast.BitAnd and (a.lo >= 0 or b.lo >= 0):    # within the non-negative one
                    return Ty(0, min(t.hi for t in (a, b) if t.lo >= 0))
                if a.lo < 0 or b.lo < 0:                            # the wider one's signed width
                    bits = max(Ty(min(t.lo, -1), t.hi).bits for t in (a, b))
                    return Ty(-(1 << (bits - 1)), (1 << (bits - 1)) - 1)
                return Ty(0, (1 << max(a.bits, b.bits)) - 1)
        if isinstance(node, ast.Call):
            name = node.func.id
            args = [self.type_of(a) for a in node.args]
            if name == "abs":
                return Ty(0, max(abs(args[0].lo), abs(args[0].hi)))
            if name in ("max", "min"):
                f = max if name == "max" else min
                return Ty(f(args[0].lo, args[1].lo), f(args[0].hi, args[1].hi))
            if name == "bitlen":
                return Ty(0, Ty(0, max(abs(args[0].lo), args[0].hi)).bits)
            if name == "shift":
                vs = [spec_shift(v, k) for v in (args[0].lo, args[0].hi) for k in (args[1].lo, args[1].hi)]
                return Ty(min(vs), max(vs))
            if name in self.routines:
                r = self.routines[name]
                if not r.results:
                    self.error(node, f"{name} returns nothing")
                return r.results[0].ty
        self.error(node, f"unsupported expression {ast.dump(node)[:60]}")

    # ------------------------------------------------------------------ expressions
    def operand(self, node):
        """The node's value as a register-file operand (a variable or constant in place, else a temp)."""
        c = self.cexpr(node)
        if c is not None:
            return self.const(c)
        if isinstance(node, ast.Name):
            return self.lookup(node, node.id)
        return self.expr(node, None)

    def expr(self, node, dest):
        """Code for node's value into dest (a Loc) or a new temp; returns where it is."""
        ty = self.type_of(node)
        if dest is None:
            dest = self.temp(ty)
        c = self.cexpr(node)
        if c is not None:
            self.move(dest, self.const(c), node)
            return dest
        if isinstance(node, ast.Name):
            self.move(dest, self.lookup(node, node.id), node)
        elif isinstance(node, ast.Attribute):
            addr, limbs, _ = self.port(node, ports.INPUTS)
            self.emit("IN", node, d=dest.addr, a=addr, n=min(dest.limbs, limbs))
            if dest.limbs > limbs:
                self.error(node, "input port narrower than its destination")
        elif isinstance(node, ast.Subscript):
            base, tty, count = self.table(node.value.id)
            idx = self.temp(self.type_of(node.slice))
            self.expr(ast.BinOp(node.slice, ast.Mult(), ast.Constant(tty.limbs)), idx)
            self.emit("IDX", node, a=idx.addr, na=idx.limbs)
            self.alu("ADD", dest, Loc(base, tty, tty.limbs, x=1), self.const(0), node)
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            self.alu("SUB", dest, self.const(0), self.operand(node.operand), node)
        elif isinstance(node, (ast.Compare, ast.BoolOp)) or isinstance(node, ast.UnaryOp):
            done = self.label("bool")
            self.move(dest, self.const(0), node)
            self.cond(node, done, False)
            self.move(dest, self.const(1), node)
            self.place(done)
        elif isinstance(node, ast.BinOp):
            self.binop(node, dest)
        elif isinstance(node, ast.Call):
            self.call_expr(node, dest)
        else:
            self.error(node, "unsupported expression")
        return dest

    def binop(self, node, dest):
        op = type(node.op)
        if op in (ast.RShift, ast.LShift):
            k = self.cexpr(node.right)
            a = self.operand(node.left)
            if k is not None:
                self.emit("SHIFT", node, d=dest.addr, n=dest.limbs, a=a.addr, na=a.limbs, sa=int(a.ty.signed),
                          xa=a.x, b=k if op is ast.RShift else -k)
            elif op is ast.RShift:
                self.shift_by(dest, a, self.operand(node.right), node)
            else:
                self.error(node, "<< needs a constant count (use shift(v, k))")
            return
        names = {ast.Add: "ADD", ast.Sub: "SUB", ast.Mult: "MUL", ast.BitAnd: "AND", ast.BitOr: "OR"}
        if op not in names:
            self.error(node, "unsupported operator")
        a = self.operand(node.left)
        b = self.operand(node.right)
        if names[op] == "MUL" and (self.aliases(dest, a) or self.aliases(dest, b)):
            t = self.temp(self.type_of(node))
            self.alu("MUL", t, a, b, node)
            self.move(dest, t, node)
        else:
            self.alu(names[op], dest, a, b, node)

    def shift_by(self, dest, a, k, node):
        self.emit("SHIFT", node, d=dest.addr, n=dest.limbs, a=a.addr, na=a.limbs, sa=int(a.ty.signed), xa=a.x,
                  b=k.addr, nb=k.limbs, sb=int(k.ty.signed), rs=1)

    @staticmethod
    def aliases(dest, src):
        return src.x == 0 and dest.addr < src.addr + src.limbs and src.addr < dest.addr + dest.limbs

    def alu(self, op, dest, a, b, node):
        if b.x or dest.x:
            self.error(node, "only the first operand of an operation can be a table entry")
        n = dest.limbs
        if op == "MUL":
            n = min(n, a.limbs + b.limbs)
        self.emit(op, node, d=dest.addr, n=n, a=a.addr, na=a.limbs, sa=int(a.ty.signed), xa=a.x,
                  b=b.addr, nb=b.limbs, sb=int(b.ty.signed))
        if op == "MUL" and n < dest.limbs:      # the product's upper limbs: its sign (or 0)
            ext = Loc(dest.addr, self.type_of_mul(a, b), n)
            self.alu("ADD", dest, ext, self.const(0), node)

    @staticmethod
    def type_of_mul(a, b):
        ps = [a.ty.lo * b.ty.lo, a.ty.lo * b.ty.hi, a.ty.hi * b.ty.lo, a.ty.hi * b.ty.hi]
        return Ty(min(ps), max(ps))

    def move(self, dest, src, node):
        if (src.addr, src.x) != (dest.addr, dest.x) or src.limbs != dest.limbs:
            self.alu("ADD", dest, src, self.const(0), node)

    def call_expr(self, node, dest):
        name = node.func.id
        if name == "abs":
            a = self.operand(node.args[0])
            done = self.label("abs")
            self.move(dest, a, node)
            self.compare(a, self.const(0), "ge", done, node)
            self.alu("SUB", dest, self.const(0), a, node)
            self.place(done)
        elif name in ("max", "min"):
            a, b = self.operand(node.args[0]), self.operand(node.args[1])
            out = self.temp(self.type_of(node)) if self.aliases(dest, b) else dest
            done = self.label(name)
            self.move(out, a, node)
            self.compare(a, b, "ge" if name == "max" else "le", done, node)
            self.move(out, b, node)
            self.place(done)
            self.move(dest, out, node)
        elif name == "bitlen":
            a = self.operand(node.args[0])
            self.emit("BITLEN", node, d=dest.addr, n=dest.limbs, a=a.addr, na=a.limbs, xa=a.x)
        elif name == "shift":
            self.shift_by(dest, self.operand(node.args[0]), self.operand(node.args[1]), node)
        elif name in self.routines:
            r = self.call(node)
            self.move(dest, r.results[0], node)
        else:
            self.error(node, f"unknown function {name}")

    def call(self, node):
        r = self.routines[node.func.id]
        if len(node.args) != len(r.params):
            self.error(node, f"{r.name} takes {len(r.params)} arguments")
        for arg, p in zip(node.args, r.params):
            self.expr(arg, p)
        self.emit("CALL", node, d=r.label)
        return r

    # ------------------------------------------------------------------ conditions
    def compare(self, a, b, cond, target, node):
        """Branch to target when `a cond b`."""
        diff = Ty(a.ty.lo - b.ty.hi, a.ty.hi - b.ty.lo)
        n = -(-(diff.bits + (not diff.signed)) // isa.LIMB)      # the flags read the difference as signed
        self.emit("CMP", node, n=n, a=a.addr, na=a.limbs, sa=int(a.ty.signed), xa=a.x,
                  b=b.addr, nb=b.limbs, sb=int(b.ty.signed))
        self.emit("BR", node, d=target, n=isa.COND[cond])

    def cond(self, node, target, when):
        """Branch to target when the condition's truth is `when`; fall through otherwise."""
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Not):
            return self.cond(node.operand, target, not when)
        if isinstance(node, ast.BoolOp):
            is_and = isinstance(node.op, ast.And)
            known = [self.static(v) for v in node.values]
            if any(k is not None for k in known):            # operands the build decides drop out
                if self.static(node) is not None:
                    if self.static(node) == when:
                        self.emit("BR", node, d=target, n=isa.COND["always"])
                    return
                node = ast.BoolOp(node.op, [v for v, k in zip(node.values, known) if k is None])
                if len(node.values) == 1:
                    return self.cond(node.values[0], target, when)
            if is_and != when:            # and-false / or-true: any operand decides
                for v in node.values:
                    self.cond(v, target, when)
            else:                         # and-true / or-false: all operands must agree
                skip = self.label("cond")
                for v in node.values[:-1]:
                    self.cond(v, skip, not when)
                self.cond(node.values[-1], target, when)
                self.place(skip)
            return
        if isinstance(node, ast.Compare):
            if len(node.ops) != 1:
                self.error(node, "one comparison at a time")
            cmp = {ast.Lt: "lt", ast.LtE: "le", ast.Gt: "gt", ast.GtE: "ge", ast.Eq: "eq", ast.NotEq: "ne"}
            c = cmp[type(node.ops[0])]
            if not when:
                c = {"lt": "ge", "ge": "lt", "le": "gt", "gt": "le", "eq": "ne", "ne": "eq"}[c]
            save = self.temp_top
            a = self.operand(node.left)
            b = self.operand(node.comparators[0])
            self.compare(a, b, c, target, node)
            self.temp_top = save
            return
        save = self.temp_top
        self.compare(self.operand(node), self.const(0), "ne" if when else "eq", target, node)
        self.temp_top = save

    # ------------------------------------------------------------------ statements
    def assign_target(self, target, value, node):
        outp = self.port(target, ports.OUTPUTS)
        if outp is not None:
            addr, limbs, _ = outp
            src = self.operand(value)
            self.emit("OUT", node, d=addr, n=limbs, a=src.addr, na=src.limbs, sa=int(src.ty.signed), xa=src.x)
            return
        if not isinstance(target, ast.Name):
            self.error(node, "assignment to a variable or an output port")
        # the last operation writes the destination's limbs: results are exact modulo 2^(16 n), and the
        # declared width holds the value (the machine checks it)
        self.expr(value, self.lookup(node, target.id))

    def declare_local(self, name, ty, node):
        r = self.routine
        if name in r.vars or name in self.globals:
            self.error(node, f"{name} declared twice")
        loc = Loc(self.alloc(ty.limbs), ty, ty.limbs, name=f"{r.name}.{name}")
        r.vars[name] = loc
        self.symbols[loc.name] = loc
        return loc

    def stmt(self, node):
        self.temp_top = 0
        self.node = node                      # for the errors of its expressions
        if isinstance(node, ast.AnnAssign):
            if not isinstance(node.target, ast.Name):
                self.error(node, "declare a variable")
            if node.target.id not in self.routine.vars:
                self.error(node, f"{node.target.id}: declarations are collected before the code")
            if node.value is not None:
                self.assign_target(node.target, node.value, node)
        elif isinstance(node, ast.Assign):
            if len(node.targets) != 1:
                self.error(node, "one target")
            t = node.targets[0]
            if isinstance(t, ast.Tuple):
                self.tuple_assign(t, node.value, node)
            else:
                self.assign_target(t, node.value, node)
        elif isinstance(node, ast.AugAssign):
            self.assign_target(node.target, ast.BinOp(node.target, node.op, node.value), node)
        elif isinstance(node, ast.Expr) and isinstance(node.value, ast.Call):
            name = node.value.func.id
            if name in isa.EVENT:
                self.emit("EV", node, a=isa.EVENT[name])
            elif name in self.routines:
                self.call(node.value)
            else:
                self.error(node, f"unknown statement call {name}")
        elif isinstance(node, ast.If) and self.static(node.test) is not None:
            self.block(node.body if self.static(node.test) else node.orelse)    # a build option
        elif isinstance(node, ast.If):
            orelse, done = self.label("else"), self.label("endif")
            self.cond(node.test, orelse, False)
            self.block(node.body)
            if node.orelse:
                self.emit("BR", node, d=done, n=isa.COND["always"])
            self.place(orelse)
            self.block(node.orelse)
            self.place(done)
        elif isinstance(node, ast.While):
            top, done = self.label("while"), self.label("wend")
            self.place(top)
            self.cond(node.test, done, False)
            self.loops.append(done)
            self.block(node.body)
            self.loops.pop()
            self.emit("BR", node, d=top, n=isa.COND["always"])
            self.place(done)
        elif isinstance(node, ast.For):
            self.for_range(node)
        elif isinstance(node, ast.Break):
            self.emit("BR", node, d=self.loops[-1], n=isa.COND["always"])
        elif isinstance(node, ast.Return):
            r, v = self.routine, node.value
            if isinstance(v, ast.Call) and v.func.id in self.routines and len(r.results) > 1:
                for res, loc in zip(self.call(v).results, r.results):     # return g(...): all of g's results
                    self.move(loc, res, node)
            else:
                for e, loc in zip(v.elts if isinstance(v, ast.Tuple) else ([v] if v else []), r.results):
                    self.expr(e, loc)
            self.emit("RET", node)
        elif isinstance(node, ast.Pass) or (isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant)):
            pass                                            # a docstring
        else:
            self.error(node, f"unsupported statement {type(node).__name__}")

    def tuple_assign(self, targets, value, node):
        names = targets.elts
        if isinstance(value, ast.Call) and value.func.id in self.routines:
            r = self.call(value)
            for t, res in zip(names, r.results):
                if not (isinstance(t, ast.Name) and t.id == "_"):
                    self.move(self.lookup(t, t.id), res, node)
            return
        if not isinstance(value, ast.Tuple) or len(value.elts) != len(names):
            self.error(node, "tuple assignment needs a tuple or a routine call")
        temps = [self.expr(v, None) for v in value.elts]        # every right-hand side first
        for t, v in zip(names, temps):
            self.move(self.lookup(t, t.id), v, node)

    def for_range(self, node):
        if not (isinstance(node.iter, ast.Call) and node.iter.func.id == "range" and isinstance(node.target, ast.Name)):
            self.error(node, "for NAME in range(...)")
        args = node.iter.args
        lo, hi = (args[0], args[1]) if len(args) == 2 else (ast.Constant(0), args[0])
        var = self.routine.vars[node.target.id]
        top, done = self.label("for"), self.label("fend")
        self.expr(lo, var)
        self.place(top)
        save = self.temp_top
        end = self.operand(hi)
        self.compare(var, end, "ge", done, node)
        self.temp_top = save
        self.loops.append(done)
        self.block(node.body)
        self.loops.pop()
        self.temp_top = 0
        self.expr(ast.BinOp(node.target, ast.Add(), ast.Constant(1)), var)
        self.emit("BR", node, d=top, n=isa.COND["always"])
        self.place(done)

    def block(self, body):
        for s in body:
            self.stmt(s)

    # ------------------------------------------------------------------ routines
    def live(self, node):
        """ast.walk without the branches of `if` the build does not take."""
        todo = [node]
        while todo:                           # breadth first, as ast.walk
            n = todo.pop(0)
            yield n
            if isinstance(n, ast.If) and self.static(n.test) is not None:
                todo += n.body if self.static(n.test) else n.orelse
            else:
                todo += ast.iter_child_nodes(n)

    def collect(self, r):
        """Parameters, declared locals, loop variables and result slots of a routine."""
        self.routine = r
        for a in r.node.args.args:
            r.params.append(self.declare_local(a.arg, self.type_annotation(a.annotation), a))
        returns = []
        for n in self.live(r.node):
            if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name):
                self.declare_local(n.target.id, self.type_annotation(n.annotation), n)
            elif isinstance(n, ast.Return) and n.value is not None:
                returns.append(n.value.elts if isinstance(n.value, ast.Tuple) else [n.value])
        for n in self.live(r.node):
            if isinstance(n, ast.For) and isinstance(n.target, ast.Name) and n.target.id not in r.vars:
                args = n.iter.args
                lo, hi = (args[0], args[1]) if len(args) == 2 else (ast.Constant(0), args[0])
                ty = self.type_of(lo).hull(Ty(self.type_of(hi).lo, self.type_of(hi).hi))
                self.declare_local(n.target.id, ty, n)
        return returns

    def result_types(self, r, returns):
        self.routine = r
        if not returns:
            return
        def types(vals):
            v = vals[0]
            if len(vals) == 1 and isinstance(v, ast.Call) and v.func.id in self.routines:
                return [loc.ty for loc in self.routines[v.func.id].results]
            return [self.type_of(v) for v in vals]
        tys = types(returns[0])
        for vals in returns[1:]:
            tys = [t.hull(u) for t, u in zip(tys, types(vals))]
        for i, t in enumerate(tys):
            loc = Loc(self.alloc(t.limbs), t, t.limbs, name=f"{r.name}.return{i}")
            r.results.append(loc)
            self.symbols[loc.name] = loc

    def module_body(self, body):
        """The module's statements, with the branches of `if OPTION:` the build does not take left out."""
        for node in body:
            if isinstance(node, ast.If):
                if self.static(node.test) is None:
                    self.error(node, "module level `if` tests a constant")
                yield from self.module_body(node.body if self.static(node.test) else node.orelse)
            else:
                yield node

    def compile(self):
        defs = []
        for node in self.module_body(self.tree.body):
            if isinstance(node, ast.Assign) and isinstance(node.targets[0], ast.Name):
                self.env[node.targets[0].id] = self.const_eval(node.value)
            elif isinstance(node, ast.AnnAssign) and node.value is None:
                ty = self.type_annotation(node.annotation)
                loc = Loc(self.alloc(ty.limbs), ty, ty.limbs, name=node.target.id)
                self.globals[node.target.id] = self.symbols[loc.name] = loc
            elif isinstance(node, ast.FunctionDef):
                r = Routine(node.name, node, label=f"routine_{node.name}")
                self.routines[node.name] = r
                defs.append(r)
            elif isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant):
                pass                                        # a docstring
            else:
                self.error(node, "module level holds constants, declarations and routines")
        if "main" not in self.routines:
            raise CompileError("no routine main")
        for v in self.first[0]:               # (the globals first: a build option's come last and leave
            self.const(v)                     # the others' addresses, which table_walk uses, as they are)
        for t in self.first[1]:
            self.table(t)

        returns = {r.name: self.collect(r) for r in defs}
        pending = list(defs)
        while pending:                       # a routine's results after those of the routines it returns
            ready = [r for r in pending if not any(isinstance(n, ast.Call) and getattr(n.func, "id", "") in
                                                   {p.name for p in pending if p is not r}
                                                   for vals in returns[r.name] for v in vals for n in ast.walk(v))]
            if not ready:
                raise CompileError("routines return each other's results")
            for r in ready:
                self.result_types(r, returns[r.name])
                pending.remove(r)
        self.emit("CALL", d=self.routines["main"].label)     # address 0: one frame per call of main
        self.emit("BR", d="start", n=isa.COND["always"])
        for r in defs:
            self.routine = r
            self.temp_base = self.top
            self.temp_max = 0
            self.place(r.label)
            self.block(r.node.body)
            self.emit("RET", r.node)
            self.alloc(self.temp_max)
        return self.link()

    def link(self):
        labels, instrs = {"start": 0}, []
        for item in self.code:
            if isinstance(item, tuple):
                labels[item[1]] = len(instrs)
            else:
                instrs.append(item)
        out = []
        for ins in instrs:
            if ins.op in ("BR", "CALL"):
                ins = isa.Instr(**{**ins.__dict__, "d": labels[ins.d]})
            out.append(ins)
        constants = {loc.addr + i for loc in self.consts.values() for i in range(loc.limbs)}
        constants |= {base + i for base, ty, count in self.tables.values() for i in range(ty.limbs * count)}
        return Program(out, [i.encode(self.addr_w) for i in out], self.regs_init, self.symbols, labels,
                       frozenset(constants), self.addr_w)


def compile_listing(path, options=None):
    """Two passes: the first finds the constants, the second places them before any routine's temps."""
    with open(path) as f:
        source = f.read()
    first = Compiler(source, str(path), options=options)
    first.compile()
    return Compiler(source, str(path), sorted(first.consts), sorted(first.tables), options).compile()
