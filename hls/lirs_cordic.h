// SPDX-License-Identifier: Apache-2.0
// normalize, cordic_vector, cordic_rotate and the angle roundings (SPEC.md section 5).
#ifndef LIRS_CORDIC_H
#define LIRS_CORDIC_H

#include "lirs_params.h"

namespace lirs {

// round(atan(2^-i) / (2 pi) * 2^28)
static const ap_uint<Z_W - 2> ATAN_Z[CORDIC_ITERS] = {
    33554432, 19808338, 10466182, 5312797, 2666708, 1334654, 667490, 333765, 166885, 83443, 41722, 20861,
    10430, 5215, 2608, 1304, 652, 326, 163, 81, 41, 20, 10, 5};

template <int W>
ap_uint<W> magnitude(ap_int<W> v) {
    return v < 0 ? ap_uint<W>(-v) : ap_uint<W>(v);
}

// k = bitlen(ref) - NORM_BITS: ref >> k lands in [2^28, 2^29) (ref > 0)
template <int W>
int norm_shift(ap_uint<W> ref) {
    return W - ref.countLeadingZeros() - NORM_BITS;
}

// v >> k, or v << -k; |v| <= ref keeps the result in [-2^29, 2^29)
template <int W>
norm_t normalize(ap_int<W> v, int k) {
    return k >= 0 ? norm_t(v >> k) : norm_t(norm_t(v) << -k);
}

struct Vec {
    z_t z;          // angle of (x, y), 2^28 per turn
    cordic_t mag;   // K |(x, y)|
};

inline Vec cordic_vector(norm_t x0, norm_t y0) {
    Vec out;
    out.z = 0;
    out.mag = 0;
    if (x0 == 0 && y0 == 0) return out;
    cordic_t x = x0, y = y0;
    z_t z = 0;
    if (x < 0) {  // pre-rotate by 180 degrees into the right half-plane
        x = -x;
        y = -y;
        z = z_t(1) << (Z_W - 1);
    }
VECTOR:
    for (int i = 0; i < CORDIC_ITERS; i++) {
#pragma HLS PIPELINE II = 1
        const cordic_t xs = x >> i, ys = y >> i;
        if (y >= 0) {
            x += ys;
            y -= xs;
            z += ATAN_Z[i];
        } else {
            x -= ys;
            y += xs;
            z -= ATAN_Z[i];
        }
    }
    out.z = z;  // modulo one turn by the width of z_t
    out.mag = x;
    return out;
}

struct Coef {
    coef_t c, s;
};

// (C, S) ~ K 2^18 (cos, sin) of the line at angle z; a line is defined modulo 180 degrees
inline Coef cordic_rotate(z_t line) {
    ap_int<Z_W> z = line.range(Z_W - 2, 0);  // modulo 180 degrees
    if (z >= (1 << (Z_W - 2))) z -= 1 << (Z_W - 1);  // [90, 180) -> [-90, 0)
    cordic_t x = cordic_t(1) << (NORM_BITS - 1), y = 0;
ROTATE:
    for (int i = 0; i < CORDIC_ITERS; i++) {
#pragma HLS PIPELINE II = 1
        const cordic_t xs = x >> i, ys = y >> i;
        if (z >= 0) {
            x -= ys;
            y += xs;
            z -= ATAN_Z[i];
        } else {
            x += ys;
            y -= xs;
            z += ATAN_Z[i];
        }
    }
    const int drop = NORM_BITS + 1 - LINE_W;
    Coef out;
    out.c = (x + (1 << (drop - 1))) >> drop;
    out.s = (y + (1 << (drop - 1))) >> drop;
    return out;
}

inline angle_t z_to_angle(z_t z) {
    const ap_uint<Z_W + 1> t = z;
    return angle_t((t + (1 << (Z_W - ANGLE_W - 1))) >> (Z_W - ANGLE_W));
}

// half of a doubled angle, rounded, as an axis in [0, 180 degrees)
inline ap_uint<ANGLE_W - 1> z_to_axis(z_t z2) {
    const ap_uint<Z_W + 1> t = z2;
    return ap_uint<ANGLE_W - 1>((t + (1 << (Z_W - ANGLE_W))) >> (Z_W - ANGLE_W + 1));
}

}  // namespace lirs

#endif
