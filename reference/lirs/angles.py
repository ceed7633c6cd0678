# SPDX-License-Identifier: Apache-2.0
"""Angle convention shared by every engine.

Pixel (x, y) = (column, row) at pixel centres, y pointing down the screen.
Angles are degrees counterclockwise as seen on the screen from the +x axis, in [0, 360).
An image-space vector (dx, dy) therefore has the screen angle atan2(-dy, dx).
"""

import math


def wrap360(deg):
    """Map any angle in degrees to [0, 360)."""
    d = math.fmod(deg, 360.0)
    if d < 0:
        d += 360.0
    return 0.0 if d >= 360.0 else d


def wrap180(deg):
    """Map an axis angle (defined modulo 180) to [0, 180)."""
    d = math.fmod(deg, 180.0)
    if d < 0:
        d += 180.0
    return 0.0 if d >= 180.0 else d


def screen_angle(dx, dy):
    """Screen angle in [0, 360) of the image-space vector (dx, dy)."""
    return wrap360(math.degrees(math.atan2(-dy, dx)))


def angle_diff(a, b, period=360.0):
    """Signed difference a - b folded into [-period/2, period/2)."""
    return (a - b + period / 2.0) % period - period / 2.0
