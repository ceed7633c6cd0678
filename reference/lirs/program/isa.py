# SPDX-License-Identifier: Apache-2.0
"""The instruction set of the post-frame engine (rtl/post/post_seq.v) and its encoding.

The engine keeps every value in a register file of 16-bit limbs (little-endian, two's complement for
signed values) and executes one instruction at a time, one limb per cycle. An operand is a base address
with a limb count and a signedness; limbs above its count read as its sign (signed) or 0 (unsigned), so
operands and results of different sizes mix freely. Results are taken modulo 2^(16 n) for the n limbs of
the destination; the compiler sizes every destination so that nothing is lost.

    op      semantics (A, B: the operands as integers; D: n limbs at d)
    ADD     D = A + B
    SUB     D = A - B
    AND     D = A & B
    OR      D = A | B
    MUL     D = A * B                    (n <= na + nb)
    SHIFT   D = A >> s if s >= 0 else A << -s, s = the immediate, or B if FLAG_REG_SHIFT
    BITLEN  D = bitlen(A mod 2^(16 na))
    CMP     flags of A - B in n limbs, no write
    IN      D = n limbs of the input ports from address a
    OUT     n limbs of A to the output ports from address d
    IDX     idx = A mod 2^addr_w (operands flagged indexed use address + idx)
    BR      if cond(flags): pc = d
    CALL    push pc + 1; pc = d
    RET     pc = pop
    EV      event a (SPEC section 4's hand-offs, see EVENTS)

ADD, SUB, AND, OR, MUL, SHIFT, BITLEN and CMP set the flags N (bit 16 n - 1 of the result) and Z
(result = 0).
"""

from dataclasses import dataclass

LIMB = 16
ADDR_W = 10                    # register-file and port addresses
REMC_ADDR_W = 11               # the REMC build's (SPEC 4.10): its program and register file pass 1 024
MAX_LIMBS = 8                  # 128-bit values at most
CALL_DEPTH = 4

OPS = ("ADD", "SUB", "AND", "OR", "MUL", "SHIFT", "BITLEN", "CMP", "IN", "OUT", "IDX", "BR", "CALL", "RET", "EV")
OPCODE = {name: i for i, name in enumerate(OPS)}
ALU_OPS = ("ADD", "SUB", "AND", "OR", "MUL", "SHIFT", "BITLEN", "CMP")

# branch conditions on the flags N and Z
CONDS = ("always", "lt", "ge", "eq", "ne", "le", "gt")
COND = {name: i for i, name in enumerate(CONDS)}

# events: what the engine hands over to the rest of the core
EVENTS = (
    "take_frame",        # wait for the descriptor of a closed frame: its fields become the input ports
    "free_descriptor",   # the descriptor is read: the streaming stage may close the next frame into it
    "label_parts",       # part_label on the frame's bank; wait: its counts become the input ports part.*
    "take_part",         # the next kept part (zeros once none is left): its moments, box, run count and
                         # cut flag into the variables ports.PART_VARS, by a pass over its runs; wait
    "walk_overlap",      # table_walk pass with the centrosymmetry overlap and the split of one line; wait
    "walk_split",        # table_walk pass with the split of one line only; wait
    "release_table",     # the line-table bank of the frame is free
    "send_record",       # the record buffer is complete: result_pack sends it (waits for a free buffer)
    "take_run",          # the part's next run into ports.RUN_VARS, or run_more = 0 after its last (the next
                         # take_run starts at its first again); wait
)
EVENT = {name: i for i, name in enumerate(EVENTS)}

def fields(addr_w=ADDR_W):
    """The instruction word: (field, bits) from the least significant bit up."""
    return (("op", 4), ("d", addr_w), ("a", addr_w), ("b", addr_w), ("n", 3), ("na", 3), ("nb", 3),
            ("sa", 1), ("sb", 1), ("xa", 1), ("rs", 1))


def word_w(addr_w=ADDR_W):
    return sum(w for _, w in fields(addr_w))


WORD_W = word_w()


@dataclass(frozen=True)
class Instr:
    """One instruction. n, na, nb are limb counts 1..MAX_LIMBS; for SHIFT without rs, b is the signed
    shift; for BR, n is the condition; xa marks an indexed A (the only operand that can be); rs: SHIFT by B."""
    op: str
    d: int = 0
    a: int = 0
    b: int = 0
    n: int = 1
    na: int = 1
    nb: int = 1
    sa: int = 0
    sb: int = 0
    xa: int = 0
    rs: int = 0
    note: str = ""             # listing line, for the program dump

    def encode(self, addr_w=ADDR_W):
        vals = dict(op=OPCODE[self.op], d=self.d, a=self.a, b=self.b & ((1 << addr_w) - 1),
                    n=(self.n if self.op == "BR" else self.n - 1), na=self.na - 1, nb=self.nb - 1,
                    sa=self.sa, sb=self.sb, xa=self.xa, rs=self.rs)
        word, pos = 0, 0
        for name, width in fields(addr_w):
            v = vals[name]
            if not 0 <= v < (1 << width):
                raise ValueError(f"{self}: field {name} = {v} does not fit {width} bits")
            word |= v << pos
            pos += width
        return word


def decode(word, addr_w=ADDR_W):
    vals, pos = {}, 0
    for name, width in fields(addr_w):
        vals[name] = (word >> pos) & ((1 << width) - 1)
        pos += width
    op = OPS[vals["op"]]
    b = vals["b"]
    if op == "SHIFT" and not vals["rs"] and b >= 1 << (addr_w - 1):
        b -= 1 << addr_w
    return Instr(op, vals["d"], vals["a"], b, vals["n"] if op == "BR" else vals["n"] + 1, vals["na"] + 1,
                 vals["nb"] + 1, vals["sa"], vals["sb"], vals["xa"], vals["rs"])
