// SPDX-License-Identifier: Apache-2.0
// REMC (SPEC.md 4.10): the post-frame stages in perspective-corrected coordinates, stage for stage with
// reference/lirs/fixed/remc.py and with its stage names. lirs_post.cpp runs them in REMC builds
// (LIRS_REMC=1) for every part of a frame whose REMC registers hold a matrix other than the identity.
#ifndef LIRS_REMC_H
#define LIRS_REMC_H

#include "lirs_stages.h"

namespace lirs {

// remc.py's constants: the register formats and the fixed-point formats of the series
constexpr int LIN_FRAC = 28;    // a11, a12, a21, a22
constexpr int OFF_FRAC = 12;    // a13, a23
constexpr int PERSP_FRAC = 40;  // a31, a32
constexpr int MOM_FRAC = 32;    // scaled moments mu^
constexpr int G_FRAC = 32;      // g^
constexpr int K_BITS = 32;      // the corrected second moments and the direction vector before L
constexpr int L_BITS = 30;      // the Jacobian L, normalised
constexpr int N_BITS = 24;      // the line normal pulled back through L
constexpr int REMC_ORDER = 4;   // the part's raw moments the series needs (the sides': 3)
constexpr int REMC_IDENTITY = 1 << LIN_FRAC;  // a11 = a22 = 1: the reset values, REMC off

constexpr int XY = imax(XW, YW);
constexpr int mw(int p, int q) { return (p + 1) * XW + (q + 1) * YW + 1; }  // raw moment m_pq (SPEC 2)

// remc.widths() (SPEC 4.10), all signed
constexpr int MU_W = NW + REMC_ORDER * XY + 1;  // mu_pq, the moments about p
constexpr int MUS_W = NW + MOM_FRAC + 1;        // mu^_pq = mu_pq 2^(32 - s(p + q)): |mu^| <= N 2^32
constexpr int G_W = G_FRAC - 1;                 // g^: |g^_1| + |g^_2| <= 2^29
constexpr int WT_W = NW + MOM_FRAC + 2;         // remc_weight's W(p, q)
constexpr int GA_W = LINE_W + XY + 3;           // the line's ga
// The datapath's other intermediates, with the bound that sizes each (signed unless noted; W0 signed, so
// one bit above remc.widths(), as it is formed before the range test):
constexpr int PV_W = XY + 2;                           // p = (pu, pv), inside the part's box
constexpr int W0_W = imax(PERSP_FRAC, 32 + XY) + 2;    // W0 = 2^40 + A31 pu + A32 pv (before the range test)
constexpr int NU_W = imax(32 + XY, LIN_FRAC + 19) + 2; // NU, NV: |A11 pu + A12 pv| < 2^(32+XY), |A13 2^16| <= 2^47
constexpr int LT_W = 32 + imax(W0_W, NU_W);            // Lt_ij = Aij W0 - N_i A3j
constexpr int RAW_W = imax(mw(4, 0), mw(0, 4)) + 1;    // the raw moments up to order 4
constexpr int POW_W = REMC_ORDER * XY + 2;             // (-pu)^i (-pv)^j, i + j <= 4: |.| < 2^(4 XY)
constexpr int TERM_W = NW + REMC_ORDER * XY + 1;       // one binomial term: |.| < N 2^(p XW + q YW)
constexpr int LOC_W = TERM_W + REMC_ORDER + 1;         // the partial sums of mu_pq: < 2^(p+q) terms' bound
constexpr int GN_W = 32 + G_FRAC + XY + 1;             // A3j << (32 + s)
constexpr int GG_W = 2 * G_W - G_FRAC;                 // (g^_i g^_j) >> 32: |.| <= 2^26
constexpr int KR_W = 2 * WT_W + 1;                     // K = M0 M2 - m1 m1^T before scaling
constexpr int KN_W = K_BITS + 3;                       // K scaled to bitlen(Kxx + Kyy) = 32 (|K_ij| <~ 2^32)
constexpr int LQ_W = L_BITS + 1;                       // Lq: |Lq_ij| < 2^30
constexpr int S_W = 2 * LQ_W + KN_W + 2;               // S = Lq K Lq^T
constexpr int REMC_AXIS_W = S_W + 2;                   // T = max(Sxx + Syy, |Sxx - Syy|, 2|Sxy|)
constexpr int NV_W = N_BITS + 1;                       // (nx, ny): |.| < 2^24
constexpr int AL_W = WT_W + NV_W + G_FRAC + 2;         // al, be before the shift
constexpr int GA0_W = AL_W + XY + 4;                   // ga before the shift
constexpr int RK_W = GA_W + 2;                         // remc_sides' be y + ga, its q (|al| >= 1)
constexpr int DC_W = XY + CENT_FRAC + 4;               // remc_centroid's d = 2^s m1 / M0: |m1| < 4 M0 for |e| <= 1/8

// The axis inputs of axis_angle: the central moments' width, or the corrected ones' in REMC builds.
constexpr int AXIS_W = REMC ? imax(M2_W, REMC_AXIS_W) : M2_W;

static_assert(GA0_W + LQ_W <= AP_INT_MAX_W && LT_W + DC_W + 14 <= AP_INT_MAX_W,
              "REMC products exceed AP_INT_MAX_W");

typedef ap_int<32> coeff_t;      // a REMC coefficient register, signed
typedef ap_int<MUS_W> mus_t;
typedef ap_int<G_W> g_t;
typedef ap_int<WT_W> wt_t;
typedef ap_int<LQ_W> lq_t;
typedef ap_int<RAW_W> raw_t;
typedef ap_int<PV_W> pv_t;

// The matrix of the REMC registers (a33 = 1).
struct RemcMatrix {
    coeff_t a11, a12, a13, a21, a22, a23, a31, a32;
};

// The part's raw moments of order 4, in REMC builds (part_moments adds them up with the others).
struct Moments4 {
    ap_uint<mw(4, 0)> m40;
    ap_uint<mw(3, 1)> m31;
    ap_uint<mw(2, 2)> m22;
    ap_uint<mw(1, 3)> m13;
    ap_uint<mw(0, 4)> m04;
};

// remc_origin
struct RemcOrigin {
    pv_t pu, pv;            // the pixel nearest the centroid
    ap_uint<W0_W> w0;       // w(p) 2^40 >= 2^38
    ap_int<NU_W> nu, nv;    // (A (pu, pv) + a_3) 2^28
    ap_int<LT_W> lt[2][2];  // w(p)^2 L 2^68
};

// remc_axis
struct RemcAxis {
    wt_t m0, m1[2];
    lq_t l[2][2];                          // Lq
    ap_int<REMC_AXIS_W> a, b, c, t;        // for axis_angle, as central_moments' A, B, C, T
};

// remc_part: a part's correction
struct RemcPart {
    RemcOrigin org;
    ap_uint<5> s;  // |x|, |y| < 2^s over the part (s <= XY)
    g_t g[2];
    RemcAxis axis;
};

// remc_line: G(u, v) = al u + be v + ga, side P is G < 0
struct RemcLine {
    coef_t al, be;
    ap_int<GA_W> ga;
};

// remc_sides: per line, both sides' pixel counts, corrected areas and first moments
struct RemcSide {
    n_t np, nq;
    wt_t mp, mq;
    wt_t m1p[2], m1q[2];
};

struct RemcDir {
    angle_t angle;
    n_t small, large;
};

// The frame's matrix: true in a REMC build whose registers hold a matrix other than the identity.
bool remc_matrix(const Regs& regs, RemcMatrix& a);

// part_moments, per run: the run's fourth-order moments, from its power sums s_p and lines y^q
void remc_moments(Moments4& m4, x_t xa, x_t xb, y_t y, ap_uint<SW0> s0, ap_uint<SW1> s1, ap_uint<SW2> s2,
                  ap_uint<SW3> s3);

// remc_origin, remc_scale, remc_gain, remc_local, remc_axis; false: the part is beyond the range (remc_range)
bool remc_part(const RemcMatrix& a, const Moments& m, const Moments4& m4, x_t xmin, x_t xmax, y_t ymin, y_t ymax,
               ap_uint<CENT_W> xc, ap_uint<CENT_W> yc, RemcPart& rm);

void remc_line(coef_t c, coef_t s, const RemcPart& rm, RemcLine& ln);

// the part's runs [first, first + count) with their lines, in stream order; m its raw moments
void remc_sides(const Run runs[MAX_RUNS], const y_t ys[MAX_RUNS], run_idx_t first, run_idx_t count, y_t ymin,
                const Moments& m, const RemcLine lines[N_LINES], const RemcPart& rm, RemcSide sides[N_LINES]);

ap_uint<8> remc_choose(const RemcSide sides[N_LINES], ap_uint<LIRS_REG_ITER_LIMIT_WIDTH> iter_limit,
                       ap_uint<LIRS_REG_EQ_THR_WIDTH> eq_thr);

RemcDir remc_direction(const RemcSide& sd, const RemcAxis& ax);

void remc_centroid(const RemcPart& rm, ap_uint<CENT_W>& xc, ap_uint<CENT_W>& yc);

}  // namespace lirs

#endif
