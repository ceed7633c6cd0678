// SPDX-License-Identifier: Apache-2.0
// Generated from reference/lirs/fixed/params.py by lirs.fixed.gen_layout; do not edit.
// Included by lirs_params.h inside namespace lirs, after MAX_W, MAX_H, MAX_RUNS, N_LINES, MAX_PARTS.
#ifndef LIRS_WIDTHS_H
#define LIRS_WIDTHS_H

static_assert(16 <= MAX_W && MAX_W <= 4096, "MAX_W must lie in 16..4096");
static_assert(16 <= MAX_H && MAX_H <= 4096, "MAX_H must lie in 16..4096");
static_assert(2 <= MAX_RUNS && MAX_RUNS <= 65535, "MAX_RUNS must lie in 2..65535");
static_assert(1 <= N_LINES && N_LINES <= 8, "N_LINES must lie in 1..8");
static_assert(1 <= MAX_PARTS && MAX_PARTS <= 255, "MAX_PARTS must lie in 1..255");

// contract constants (SPEC section 1)
constexpr int ANGLE_W = 24;
constexpr int Z_W = 28;
constexpr int CORDIC_W = 32;
constexpr int CORDIC_ITERS = 24;
constexpr int NORM_BITS = 29;
constexpr int LINE_W = 20;
constexpr int CENT_FRAC = 16;
constexpr int Q_FRAC = 16;

// SPEC section 2
constexpr int XW = clog2(MAX_W);
constexpr int YW = clog2(MAX_H);
constexpr int RW = bitlen(MAX_RUNS);
constexpr int NW = XW + YW + 1;
constexpr int MW00 = XW + YW + 1;
constexpr int MW01 = XW + 2 * YW + 1;
constexpr int MW02 = XW + 3 * YW + 1;
constexpr int MW03 = XW + 4 * YW + 1;
constexpr int MW10 = 2 * XW + YW + 1;
constexpr int MW11 = 2 * XW + 2 * YW + 1;
constexpr int MW12 = 2 * XW + 3 * YW + 1;
constexpr int MW20 = 3 * XW + YW + 1;
constexpr int MW21 = 3 * XW + 2 * YW + 1;
constexpr int MW30 = 4 * XW + YW + 1;
constexpr int SW0 = XW + 1;
constexpr int SW1 = 2 * XW + 1;
constexpr int SW2 = 3 * XW + 1;
constexpr int SW3 = 4 * XW + 1;
constexpr int M2_W = NW + imax(imax(MW20, MW11), MW02) + 2;
constexpr int M3_W = 2 * NW + imax(imax(imax(MW30, MW21), MW12), MW03) + 5;
constexpr int D_W = NW + LINE_W - 1;
constexpr int K_W = LINE_W + imax(NW + YW, MW10) + 1;
constexpr int Q_W = LINE_W + imax(XW, YW) + 1;
constexpr int DIR_W = NW + imax(MW10, MW01) + 2;
constexpr int CENT_W = imax(XW, YW) + CENT_FRAC;

#endif
