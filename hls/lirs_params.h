// Core parameters, contract constants and every derived width (SPEC.md sections 1 and 2).
// Override the parameters with -DLIRS_MAX_W=... (Makefile, lirs_hls.tcl); the ranges are checked here.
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

namespace lirs {

constexpr int MAX_W = LIRS_MAX_W;
constexpr int MAX_H = LIRS_MAX_H;
constexpr int MAX_RUNS = LIRS_MAX_RUNS;
constexpr int N_LINES = LIRS_N_LINES;

static_assert(16 <= MAX_W && MAX_W <= 4096 && 16 <= MAX_H && MAX_H <= 4096, "MAX_W and MAX_H must lie in 16..4096");
static_assert(2 <= MAX_RUNS && MAX_RUNS <= 65535, "MAX_RUNS must lie in 2..65535");
static_assert(1 <= N_LINES && N_LINES <= 8, "N_LINES must lie in 1..8");

constexpr int imax(int a, int b) { return a > b ? a : b; }

constexpr int bitlen(long long v) {
    int n = 0;
    for (; v > 0; v >>= 1) n++;
    return n;
}

// bits that index 0..n-1, as Verilog's $clog2 (at least 1)
constexpr int clog2(int n) { return imax(1, bitlen(n - 1)); }

// Contract constants, the same for every parameter set.
constexpr int ANGLE_W = 24;
constexpr int Z_W = 28;
constexpr int CORDIC_W = 32;
constexpr int CORDIC_ITERS = 24;
constexpr int NORM_BITS = 29;
constexpr int LINE_W = 20;
constexpr int CENT_FRAC = 16;
constexpr int Q_FRAC = 16;
constexpr int CORDIC_KQ = 107922;
constexpr int LEN_W = 16;  // the saturating beat and line counters of frame_ctrl

// SPEC section 2: each width is the bound proved there.
constexpr int XW = clog2(MAX_W);
constexpr int YW = clog2(MAX_H);
constexpr int RW = bitlen(MAX_RUNS);
constexpr int NW = XW + YW + 1;
constexpr int MW(int p, int q) { return (p + 1) * XW + (q + 1) * YW + 1; }
constexpr int SW(int p) { return (p + 1) * XW + 1; }
constexpr int M2_W = NW + imax(imax(MW(2, 0), MW(1, 1)), MW(0, 2)) + 2;
constexpr int M3_W = 2 * NW + imax(imax(MW(3, 0), MW(2, 1)), imax(MW(1, 2), MW(0, 3))) + 5;
constexpr int D_W = NW + LINE_W - 1;
constexpr int K_W = LINE_W + imax(NW + YW, MW(1, 0)) + 1;
constexpr int Q_W = LINE_W + imax(XW, YW) + 1;
constexpr int DIR_W = NW + imax(MW(1, 0), MW(0, 1)) + 2;
constexpr int CENT_W = imax(XW, YW) + CENT_FRAC;

static_assert(MW(3, 0) <= 64 && MW(0, 3) <= 64, "record moment fields are 64 bits");
static_assert(M3_W + NW + 2 <= AP_INT_MAX_W, "central-moment products exceed AP_INT_MAX_W");

typedef ap_uint<XW> x_t;           // column of an accepted pixel
typedef ap_uint<YW> y_t;           // line of a processed line
typedef ap_uint<XW + 1> w_t;       // W_f <= MAX_W
typedef ap_uint<YW + 1> h_t;       // H_f <= MAX_H
typedef ap_uint<LEN_W> len_t;
typedef ap_uint<NW> n_t;           // pixel counts: N, split areas, overlap
typedef ap_uint<RW> run_idx_t;     // 0..MAX_RUNS
typedef ap_int<NORM_BITS + 1> norm_t;
typedef ap_int<CORDIC_W> cordic_t;
typedef ap_uint<Z_W> z_t;
typedef ap_uint<ANGLE_W> angle_t;
typedef ap_int<LINE_W> coef_t;
typedef ap_uint<D_W> d_t;
typedef ap_int<Q_W> q_t;

}  // namespace lirs

#endif
