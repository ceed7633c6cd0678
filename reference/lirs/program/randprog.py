# SPDX-License-Identifier: Apache-2.0
"""Random listings for testing the compiler, the machine and the RTL engine against Python's integers.

random_listing(rng) returns (listing, expected): a program whose main computes a chain of random
expressions (every operator and builtin of the listing language, signed and unsigned operands of 1 to
56 bits) into declared variables, and the values Python gives those variables.
"""

from .compiler import spec_shift

OPS = ("+", "-", "*", "&", "|")


def wrap(v, width, signed):
    v &= (1 << width) - 1
    return v - (1 << width) if signed and v >> (width - 1) else v


def random_listing(rng, n_vars=10, n_stmts=60):
    names, types, values = [], [], {}
    lines = ["def main():", "    take_frame()"]
    for k in range(n_vars):
        width, signed = int(rng.integers(1, 57)), bool(rng.integers(0, 2))
        signed = signed and width > 1
        v = wrap(int(rng.integers(0, 1 << 62)) * int(rng.integers(1, 5)), width, signed)
        name = f"v{k}"
        lines.append(f"    {name}: {'s' if signed else 'u'}({width}) = {v}")
        names.append(name)
        types.append((width, signed))
        values[name] = v
    for _ in range(n_stmts):
        t = int(rng.integers(0, n_vars))
        a, b = (names[int(i)] for i in rng.integers(0, n_vars, 2))
        kind = int(rng.integers(0, 9))
        if kind < 5:
            op = OPS[kind]
            expr, val = f"{a} {op} {b}", eval(f"values['{a}'] {op} values['{b}']")
        elif kind == 5:
            k = int(rng.integers(-64, 65))
            expr, val = (f"{a} >> {k}", values[a] >> k) if k >= 0 else (f"{a} << {-k}", values[a] << -k)
        elif kind == 6:                         # a shift by a variable, as normalize does
            k = int(rng.integers(-40, 41))
            expr, val = f"shift({a}, {k} + 0 * {b})", spec_shift(values[a], k)
        elif kind == 7:
            expr, val = f"bitlen(abs({a}))", abs(values[a]).bit_length()
        else:
            c = int(rng.integers(-(1 << 20), 1 << 20))
            expr, val = f"max({a}, min({b}, {c}))", max(values[a], min(values[b], c))
        width, signed = types[t]
        # keep the declared width: wrap the value as two's complement / modulo 2^W
        if signed:
            lines.append(f"    {names[t]} = (({expr}) + {1 << (width - 1)} & {(1 << width) - 1}) - {1 << (width - 1)}")
        else:
            lines.append(f"    {names[t]} = ({expr}) & {(1 << width) - 1}")
        values[names[t]] = wrap(val, width, signed)
    lines.append("    send_record()")
    return "\n".join(lines) + "\n", {f"main.{n}": v for n, v in values.items()}
