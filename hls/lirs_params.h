// SPDX-License-Identifier: Apache-2.0
// Core parameters, contract constants and every derived width (SPEC.md sections 1 and 2).
// Override the parameters with -DLIRS_MAX_W=... (Makefile, lirs_hls.tcl); lirs_widths.h checks the ranges.
// LIRS_REMC (0 or 1) is the build option REMC: 1 adds the REMC correction (SPEC 4.10) and its registers.
#ifndef LIRS_PARAMS_H
#define LIRS_PARAMS_H

#include <ap_int.h>

#ifndef LIRS_MAX_W
#define LIRS_MAX_W 2048
#endif
#ifndef LIRS_MAX_H
#define LIRS_MAX_H 2048
#endif
#ifndef LIRS_MAX_RUNS
#define LIRS_MAX_RUNS 4096
#endif
#ifndef LIRS_N_LINES
#define LIRS_N_LINES 2
#endif
#ifndef LIRS_MAX_PARTS
#define LIRS_MAX_PARTS 16
#endif
#ifndef LIRS_REMC
#define LIRS_REMC 0
#endif

namespace lirs {

constexpr int MAX_W = LIRS_MAX_W;
constexpr int MAX_H = LIRS_MAX_H;
constexpr int MAX_RUNS = LIRS_MAX_RUNS;
constexpr int N_LINES = LIRS_N_LINES;
constexpr int MAX_PARTS = LIRS_MAX_PARTS;
constexpr int REMC = LIRS_REMC;
static_assert(REMC == 0 || REMC == 1, "REMC must be 0 or 1");

constexpr int imax(int a, int b) { return a > b ? a : b; }

constexpr int bitlen(long long v) {
    int n = 0;
    for (; v > 0; v >>= 1) n++;
    return n;
}

// bits that index 0..n-1, as Verilog's $clog2 (at least 1)
constexpr int clog2(int n) { return imax(1, bitlen(n - 1)); }

#include "lirs_widths.h"  // the ranges, the contract constants and the widths (SPEC 1, 2)

constexpr int CORDIC_KQ = 107922;
constexpr int LEN_W = 16;  // the saturating beat and line counters of frame_ctrl

static_assert(MW30 <= 64 && MW03 <= 64, "record moment fields are 64 bits");
static_assert(M3_W + NW + 2 <= AP_INT_MAX_W, "central-moment products exceed AP_INT_MAX_W");

typedef ap_uint<XW> x_t;           // column of an accepted pixel
typedef ap_uint<YW> y_t;           // line of a processed line
typedef ap_uint<XW + 1> w_t;       // W_f <= MAX_W
typedef ap_uint<YW + 1> h_t;       // H_f <= MAX_H
typedef ap_uint<LEN_W> len_t;
typedef ap_uint<NW> n_t;           // pixel counts: N, split areas, overlap
typedef ap_uint<RW> run_idx_t;     // 0..MAX_RUNS
typedef ap_uint<8> part_idx_t;     // 0..MAX_PARTS
typedef ap_int<NORM_BITS + 1> norm_t;
typedef ap_int<CORDIC_W> cordic_t;
typedef ap_uint<Z_W> z_t;
typedef ap_uint<ANGLE_W> angle_t;
typedef ap_int<LINE_W> coef_t;
typedef ap_uint<D_W> d_t;
typedef ap_int<Q_W> q_t;

}  // namespace lirs

#endif
