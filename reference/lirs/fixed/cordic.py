# SPDX-License-Identifier: Apache-2.0
"""normalize, cordic_vector and cordic_rotate: the integer CORDIC of SPEC.md section 5.

Integers only; >> is the arithmetic (floor) shift on every path, as in the hardware.
"""

from .params import ANGLE_W, ATAN_Z, CORDIC_ITERS, CORDIC_W, LINE_W, NORM_BITS, Z_W, check_width

Z_MASK = (1 << Z_W) - 1
HALF_TURN_Z = 1 << (Z_W - 1)


def norm_shift(ref):
    """Shift k that brings ref (>= 0) just below 2^NORM_BITS: ref >> k < 2^NORM_BITS <= (ref >> k) << 1."""
    return ref.bit_length() - NORM_BITS


def shift(v, k):
    """v >> k for k >= 0, v << -k otherwise (both exact integer operations)."""
    return v >> k if k >= 0 else v << -k


def normalize(values, ref):
    """Scale every value by the same power of two so that |ref| lands in [2^28, 2^29).

    Every |value| must be <= ref; the results then lie in [-2^29, 2^29).
    """
    k = norm_shift(ref)
    out = [shift(v, k) for v in values]
    for v in out:
        check_width("normalized", v, NORM_BITS + 1, signed=True)
    return out, k


def cordic_vector(x, y):
    """Angle of (x, y) as a Z_W binary angle in [0, 2^Z_W), and the magnitude times the CORDIC gain.

    x, y are normalized integers. (0, 0) gives angle 0, magnitude 0.
    """
    if x == 0 and y == 0:
        return 0, 0
    z = 0
    if x < 0:                       # pre-rotate by 180 degrees into the right half-plane
        x, y, z = -x, -y, HALF_TURN_Z
    for i in range(CORDIC_ITERS):
        if y >= 0:
            x, y, z = x + (y >> i), y - (x >> i), z + ATAN_Z[i]
        else:
            x, y, z = x - (y >> i), y + (x >> i), z - ATAN_Z[i]
        check_width("cordic x", x, CORDIC_W, signed=True)
        check_width("cordic y", y, CORDIC_W, signed=True)
    return z & Z_MASK, x


def cordic_rotate(z):
    """(C, S) ~ K 2^(LINE_W-2) (cos, sin) of a *line* at Z_W binary angle z (a line is defined mod 180 degrees).

    The angle is first folded into [-90, 90) degrees; the outputs are rounded to LINE_W bits.
    """
    z &= (HALF_TURN_Z - 1)          # mod 180 degrees
    if z >= HALF_TURN_Z >> 1:       # [90, 180) -> [-90, 0)
        z -= HALF_TURN_Z
    x, y = 1 << (NORM_BITS - 1), 0
    for i in range(CORDIC_ITERS):
        if z >= 0:
            x, y, z = x - (y >> i), y + (x >> i), z - ATAN_Z[i]
        else:
            x, y, z = x + (y >> i), y - (x >> i), z + ATAN_Z[i]
        check_width("cordic x", x, CORDIC_W, signed=True)
        check_width("cordic y", y, CORDIC_W, signed=True)
    drop = NORM_BITS + 1 - LINE_W       # 2^28 * K < 2^29: keep LINE_W signed bits
    c = (x + (1 << (drop - 1))) >> drop
    s = (y + (1 << (drop - 1))) >> drop
    return check_width("C", c, LINE_W, signed=True), check_width("S", s, LINE_W, signed=True)


def vector_z(x, y):
    """CORDIC angle of the vector (x, y), normalised to its larger component."""
    (vx, vy), _ = normalize([x, y], max(abs(x), abs(y)))
    return cordic_vector(vx, vy)[0]


def z_to_angle(z):
    """Round a Z_W binary angle to the ANGLE_W binary angle of the record, mod one turn."""
    g = Z_W - ANGLE_W
    return ((z + (1 << (g - 1))) >> g) & ((1 << ANGLE_W) - 1)


def z_to_axis(z2):
    """Half of a doubled Z_W angle, rounded to ANGLE_W bits, as an axis in [0, 180 degrees)."""
    g = Z_W - ANGLE_W + 1
    return ((z2 + (1 << (g - 1))) >> g) & ((1 << (ANGLE_W - 1)) - 1)
