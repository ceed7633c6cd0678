# SPDX-License-Identifier: Apache-2.0
"""The integer CORDIC against math.atan2 / cos / sin over its whole input range (SPEC section 5)."""

import math

import numpy as np
import pytest

from lirs.fixed.cordic import cordic_rotate, cordic_vector, normalize, z_to_angle
from lirs.fixed.params import ATAN_Z, CORDIC_ITERS, CORDIC_KQ, LINE_W, Z_W

TURN_Z = 1 << Z_W


def turn_err_deg(z, ref_rad):
    """Angular difference in degrees between a Z_W binary angle and an angle in radians."""
    d = z / TURN_Z * 360.0 - math.degrees(ref_rad)
    return abs((d + 180.0) % 360.0 - 180.0)


def test_tables_match_their_definition():
    assert ATAN_Z == tuple(round(math.atan(2.0 ** -i) / (2 * math.pi) * TURN_Z) for i in range(CORDIC_ITERS))
    k = math.prod(math.sqrt(1 + 2.0 ** (-2 * i)) for i in range(CORDIC_ITERS))
    assert CORDIC_KQ == round(k * 65536)


def vector_inputs():
    rng = np.random.default_rng(11)
    big = [(1 << 100) - 1, -(1 << 100), 1, -1, 0, 3, 7 << 60]
    pts = [(x, y) for x in big for y in big if (x, y) != (0, 0)]
    pts += [(int(a), int(b)) for a, b in rng.integers(-(1 << 62), 1 << 62, (3000, 2))]
    pts += [(int(a), int(b)) for a, b in rng.integers(-50, 50, (500, 2)) if (a, b) != (0, 0)]
    return pts


def test_vectoring_angle_and_gain():
    worst = 0.0
    for x, y in vector_inputs():
        (vx, vy), _ = normalize([x, y], max(abs(x), abs(y)))
        z, mag = cordic_vector(vx, vy)
        assert 0 <= z < TURN_Z
        worst = max(worst, turn_err_deg(z, math.atan2(y, x)))
        assert mag == pytest.approx(math.hypot(vx, vy) * CORDIC_KQ / 65536, rel=1e-4, abs=4)
    assert worst < 2e-4


def test_vectoring_zero_vector():
    assert cordic_vector(0, 0) == (0, 0)


def test_record_angle_rounding():
    assert z_to_angle(TURN_Z - 1) == 0
    assert z_to_angle(8) == 1 and z_to_angle(7) == 0


@pytest.mark.parametrize("step", [1, 7919])
def test_rotation_is_a_line_direction(step):
    scale = (1 << 18) * CORDIC_KQ / 65536
    for z in range(0, TURN_Z, TURN_Z // 4096 * step + 12345):
        c, s = cordic_rotate(z)
        assert max(abs(c), abs(s)) < 1 << (LINE_W - 1)
        phi = z / TURN_Z * 2 * math.pi
        # a line: (c, s) is parallel to (cos phi, sin phi) up to sign
        assert abs(c * math.sin(phi) - s * math.cos(phi)) / scale < 2e-5
        assert math.hypot(c, s) == pytest.approx(scale, rel=1e-5)
        assert c >= -2  # folded into [-90, 90) degrees
