// SPDX-License-Identifier: Apache-2.0
// REMC (SPEC.md 4.10) in REMC builds: remc_origin, remc_scale, remc_local, remc_gain, remc_weight,
// remc_axis (remc_part), remc_line, remc_sides, remc_choose, remc_direction and remc_centroid, bit for
// bit as reference/lirs/fixed/remc.py. Every >> is the arithmetic (floor) shift and every division a
// floor division, as Python's; each intermediate has the width of its bound (lirs_remc.h), and the
// products widen as ap_int products do before they are assigned.
#include "lirs_remc.h"

#include "lirs_cordic.h"

namespace lirs {
namespace {

constexpr int ORD1 = REMC_ORDER + 1;

// comb(n, k), n <= 4
const ap_uint<3> BINOM[ORD1][ORD1] = {{1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};

// bitlen of a non-negative value
template <int W>
int bitlen_of(ap_uint<W> v) {
    return W - v.countLeadingZeros();
}

// remc.norm_to's shift of one value into OUT bits: v >> k, or v << -k (k < 0 only when |v| << -k fits)
template <int OUT, int W>
ap_int<OUT> shift_to(ap_int<W> v, int k) {
    return k >= 0 ? ap_int<OUT>(v >> k) : ap_int<OUT>(ap_int<OUT>(v) << -k);
}

// Python's num // den for den > 0, in num's width (|quotient| <= |num|)
template <int N, int D>
ap_int<N> floor_div(ap_int<N> num, ap_uint<D> den) {
    const ap_uint<N> mag = magnitude(num);
    const ap_uint<N> q = mag / den;
    if (num >= 0) return ap_int<N>(q);
    const bool exact = ap_uint<N + D>(q) * den == mag;
    return ap_int<N>(-ap_int<N + 1>(q) - (exact ? 0 : 1));
}

template <int W>
ap_int<W> max2(ap_int<W> a, ap_int<W> b) {
    return a > b ? a : b;
}

// sum_{x=0..t} x^p for p = 1..4 (all 0 for t = -1), as lirs.fixed.stream.faulhaber
struct PowerSums {
    ap_uint<SW1> f1;
    ap_uint<SW2> f2;
    ap_uint<SW3> f3;
    ap_uint<5 * XW + 1> f4;
};

PowerSums power_sums(ap_int<XW + 1> t) {
    PowerSums s;
    const ap_uint<XW + 1> u = t < 0 ? ap_uint<XW + 1>(0) : ap_uint<XW + 1>(t);
    const ap_uint<2 * XW + 2> uu = ap_uint<2 * XW + 2>(u) * (u + 1);  // u (u + 1)
    s.f1 = uu >> 1;
    s.f2 = ap_uint<3 * XW + 4>(uu) * (2 * u + 1) / 6;
    s.f3 = ap_uint<SW3>(s.f1) * s.f1;
    s.f4 = ap_uint<5 * XW + 4>(s.f2) * (3 * uu - 1) / 5;  // f2 (3 u (u + 1) - 1) / 5, 0 for u = 0
    return s;
}

// the raw moments of the pixels [lo, hi] of line y, added to m (as part_moments does for a whole run)
void add_segment(Moments& m, x_t lo, x_t hi, y_t y) {
    const ap_uint<2 * YW> y2 = ap_uint<2 * YW>(y) * y;
    const ap_uint<3 * YW> y3 = y2 * y;
    const PowerSums a = power_sums(hi), b = power_sums(ap_int<XW + 1>(lo) - 1);
    const ap_uint<SW0> s0 = hi - lo + 1;
    const ap_uint<SW1> s1 = a.f1 - b.f1;
    const ap_uint<SW2> s2 = a.f2 - b.f2;
    const ap_uint<SW3> s3 = a.f3 - b.f3;
    m.m00 += s0;
    m.m10 += s1;
    m.m20 += s2;
    m.m30 += s3;
    m.m01 += y * s0;
    m.m11 += y * s1;
    m.m21 += y * s2;
    m.m02 += y2 * s0;
    m.m12 += y2 * s1;
    m.m03 += y3 * s0;
}

void clear(Moments& m) { m.m00 = m.m10 = m.m01 = m.m20 = m.m11 = m.m02 = m.m30 = m.m21 = m.m12 = m.m03 = 0; }

// raw moments as a table r[p][q], p + q <= 3 (remc_part adds the fourth order)
void raw_table(const Moments& m, raw_t r[ORD1][ORD1]) {
    r[0][0] = m.m00;
    r[1][0] = m.m10;
    r[0][1] = m.m01;
    r[2][0] = m.m20;
    r[1][1] = m.m11;
    r[0][2] = m.m02;
    r[3][0] = m.m30;
    r[2][1] = m.m21;
    r[1][2] = m.m12;
    r[0][3] = m.m03;
}

// remc_origin: p, W0 = w(p) 2^40, NU, NV and Lt; false when w(p) < 1/4
bool remc_origin(const RemcMatrix& a, ap_uint<CENT_W> xc, ap_uint<CENT_W> yc, RemcOrigin& o) {
    const ap_uint<CENT_W + 1> half = ap_uint<CENT_W + 1>(1) << (CENT_FRAC - 1);
    o.pu = (xc + half) >> CENT_FRAC;
    o.pv = (yc + half) >> CENT_FRAC;
    const ap_int<W0_W> w0 = (ap_int<W0_W>(1) << PERSP_FRAC) + a.a31 * o.pu + a.a32 * o.pv;
    if (w0 < (ap_int<W0_W>(1) << (PERSP_FRAC - 2))) return false;
    o.w0 = w0;
    o.nu = a.a11 * o.pu + a.a12 * o.pv + (ap_int<NU_W>(a.a13) << (LIN_FRAC - OFF_FRAC));
    o.nv = a.a21 * o.pu + a.a22 * o.pv + (ap_int<NU_W>(a.a23) << (LIN_FRAC - OFF_FRAC));
    o.lt[0][0] = a.a11 * w0 - o.nu * a.a31;
    o.lt[0][1] = a.a12 * w0 - o.nu * a.a32;
    o.lt[1][0] = a.a21 * w0 - o.nv * a.a31;
    o.lt[1][1] = a.a22 * w0 - o.nv * a.a32;
    return true;
}

// remc_scale: s = bitlen of the part's largest distance from p along x or y
ap_uint<5> remc_scale(const RemcOrigin& o, x_t xmin, x_t xmax, y_t ymin, y_t ymax) {
    typedef ap_int<XY + 2> d_t;
    const d_t du = max2(d_t(o.pu - xmin), d_t(xmax - o.pu));
    const d_t dv = max2(d_t(o.pv - ymin), d_t(ymax - o.pv));
    const d_t d = max2(du, dv);  // >= 0: p lies in the part's box
    return bitlen_of(ap_uint<XY + 1>(d));
}

// remc_local: the moments about p, exact (the binomial expansion of the raw ones), then scaled:
// mu^_pq = (mu_pq << 32) >> (s (p + q)), for p + q <= order
void remc_local(const raw_t m[ORD1][ORD1], int order, const RemcOrigin& o, ap_uint<5> s, mus_t out[ORD1][ORD1]) {
    ap_int<POW_W> pu_k[ORD1], pv_k[ORD1];  // (-pu)^k, (-pv)^k
    pu_k[0] = pv_k[0] = 1;
POWERS:
    for (int k = 1; k < ORD1; k++) {
        pu_k[k] = pu_k[k - 1] * -o.pu;
        pv_k[k] = pv_k[k - 1] * -o.pv;
    }
LOCAL:
    for (int p = 0; p < ORD1; p++) {
        for (int q = 0; q < ORD1; q++) {
            if (p + q > order) continue;
            ap_int<LOC_W> mu = 0;
        TERMS:
            for (int i = 0; i <= p; i++) {
                for (int j = 0; j <= q; j++) {
                    const ap_int<POW_W> c = pu_k[p - i] * pv_k[q - j];
                    const ap_int<TERM_W> t = c * m[i][j];
                    mu += BINOM[p][i] * BINOM[q][j] * t;
                }
            }
            out[p][q] = (ap_int<LOC_W + MOM_FRAC>(mu) << MOM_FRAC) >> (int(s) * (p + q));
        }
    }
}

// remc_gain: g^ = (a31, a32) 2^s / w(p) in 2^-32 units; false when |g^_1| + |g^_2| > 2^29
bool remc_gain(const RemcMatrix& a, const RemcOrigin& o, ap_uint<5> s, g_t g[2]) {
    const ap_int<GN_W> g1 = floor_div(ap_int<GN_W>(a.a31) << (G_FRAC + int(s)), o.w0);
    const ap_int<GN_W> g2 = floor_div(ap_int<GN_W>(a.a32) << (G_FRAC + int(s)), o.w0);
    if (magnitude(g1) + magnitude(g2) > (ap_uint<GN_W + 1>(1) << (G_FRAC - 3))) return false;
    g[0] = g1;
    g[1] = g2;
    return true;
}

// remc_weight: sum x^p y^q (1 + e)^-(3+p+q) to second order in e, in mu^ units (p + q + 2 <= the order)
wt_t remc_weight(const mus_t mu[ORD1][ORD1], const g_t g[2], const ap_int<GG_W> gg[3], int p, int q) {
    const int k = 3 + p + q;
    const ap_int<G_W + MUS_W + 1> u1 = g[0] * mu[p + 1][q] + g[1] * mu[p][q + 1];
    const ap_int<G_W + MUS_W + 1 - G_FRAC> t1 = u1 >> G_FRAC;
    const ap_int<GG_W + MUS_W + 2> u2 =
        gg[0] * mu[p + 2][q] + 2 * (gg[1] * mu[p + 1][q + 1]) + gg[2] * mu[p][q + 2];
    const ap_int<GG_W + MUS_W + 2 - G_FRAC> t2 = u2 >> G_FRAC;
    return mu[p][q] - k * t1 + (k * (k + 1) / 2) * t2;
}

// (g^_i g^_j) >> 32
void gain_products(const g_t g[2], ap_int<GG_W> gg[3]) {
    gg[0] = (g[0] * g[0]) >> G_FRAC;
    gg[1] = (g[0] * g[1]) >> G_FRAC;
    gg[2] = (g[1] * g[1]) >> G_FRAC;
}

// remc_axis: S = Lq K Lq^T up to a positive factor, with M0, m1 and Lq
void remc_axis(const mus_t mu[ORD1][ORD1], const g_t g[2], const RemcOrigin& o, RemcAxis& ax) {
    ap_int<GG_W> gg[3];
    gain_products(g, gg);
    const wt_t m0 = remc_weight(mu, g, gg, 0, 0);
    const wt_t m1x = remc_weight(mu, g, gg, 1, 0), m1y = remc_weight(mu, g, gg, 0, 1);
    const wt_t m2xx = remc_weight(mu, g, gg, 2, 0), m2xy = remc_weight(mu, g, gg, 1, 1);
    const wt_t m2yy = remc_weight(mu, g, gg, 0, 2);
    const ap_int<KR_W> kxx = m0 * m2xx - m1x * m1x;
    const ap_int<KR_W> kxy = m0 * m2xy - m1x * m1y;
    const ap_int<KR_W> kyy = m0 * m2yy - m1y * m1y;
    const ap_int<KR_W + 1> tr = kxx + kyy;
    const int kk = bitlen_of(ap_uint<KR_W + 1>(tr < 1 ? ap_int<KR_W + 1>(1) : tr)) - K_BITS;
    const ap_int<KN_W> nxx = shift_to<KN_W>(kxx, kk), nxy = shift_to<KN_W>(kxy, kk), nyy = shift_to<KN_W>(kyy, kk);
    ap_uint<LT_W> big = 0;
LT_MAX:
    for (int i = 0; i < 4; i++) {
        const ap_uint<LT_W> v = magnitude(o.lt[i / 2][i % 2]);
        if (v > big) big = v;
    }
    const int kl = bitlen_of(big) - L_BITS;
    const lq_t l11 = shift_to<LQ_W>(o.lt[0][0], kl), l12 = shift_to<LQ_W>(o.lt[0][1], kl);
    const lq_t l21 = shift_to<LQ_W>(o.lt[1][0], kl), l22 = shift_to<LQ_W>(o.lt[1][1], kl);
    // Y = Lq K, S = Y Lq^T
    const ap_int<LQ_W + KN_W + 1> y11 = l11 * nxx + l12 * nxy, y12 = l11 * nxy + l12 * nyy;
    const ap_int<LQ_W + KN_W + 1> y21 = l21 * nxx + l22 * nxy, y22 = l21 * nxy + l22 * nyy;
    const ap_int<S_W> sxx = y11 * l11 + y12 * l12, sxy = y11 * l21 + y12 * l22, syy = y21 * l21 + y22 * l22;
    // rounding can leave S a hair off positive semidefinite: T bounds |A - C| and 2|B| all the same
    typedef ap_int<REMC_AXIS_W> ax_t;
    const ax_t sum = sxx + syy, dif = magnitude(ap_int<S_W + 1>(sxx - syy)), two = ap_int<S_W + 2>(magnitude(sxy)) << 1;
    ax.t = max2(max2(sum, dif), two);
    ax.a = sxx;
    ax.b = sxy;
    ax.c = syy;
    ax.m0 = m0;
    ax.m1[0] = m1x;
    ax.m1[1] = m1y;
    ax.l[0][0] = l11;
    ax.l[0][1] = l12;
    ax.l[1][0] = l21;
    ax.l[1][1] = l22;
}

// q = K // D, r = K - q D of remc_sides' lines, D = |al|
struct RDda {
    ap_int<RK_W> q;
    ap_uint<LINE_W> r;
};

RDda rfloor_divmod(ap_int<RK_W> k, ap_uint<LINE_W> d) {
    RDda out;
    out.q = floor_div(k, d);
    out.r = k - out.q * d;
    return out;
}


}  // namespace

bool remc_matrix(const Regs& regs, RemcMatrix& a) {
#if LIRS_REMC
    a.a11 = regs.remc.a11;
    a.a12 = regs.remc.a12;
    a.a13 = regs.remc.a13;
    a.a21 = regs.remc.a21;
    a.a22 = regs.remc.a22;
    a.a23 = regs.remc.a23;
    a.a31 = regs.remc.a31;
    a.a32 = regs.remc.a32;
    return !(a.a11 == REMC_IDENTITY && a.a12 == 0 && a.a13 == 0 && a.a21 == 0 && a.a22 == REMC_IDENTITY &&
             a.a23 == 0 && a.a31 == 0 && a.a32 == 0);
#else
    (void)regs;
    a.a11 = a.a22 = REMC_IDENTITY;
    a.a12 = a.a13 = a.a21 = a.a23 = a.a31 = a.a32 = 0;
    return false;
#endif
}

void remc_moments(Moments4& m4, x_t xa, x_t xb, y_t y, ap_uint<SW0> s0, ap_uint<SW1> s1, ap_uint<SW2> s2,
                  ap_uint<SW3> s3) {
    const ap_uint<2 * YW> y2 = ap_uint<2 * YW>(y) * y;
    const ap_uint<3 * YW> y3 = y2 * y;
    const ap_uint<4 * YW> y4 = y3 * y;
    const ap_uint<5 * XW + 1> s4 = power_sums(xb).f4 - power_sums(ap_int<XW + 1>(xa) - 1).f4;
    m4.m40 += s4;
    m4.m31 += y * s3;
    m4.m22 += y2 * s2;
    m4.m13 += y3 * s1;
    m4.m04 += y4 * s0;
}

bool remc_part(const RemcMatrix& a, const Moments& m, const Moments4& m4, x_t xmin, x_t xmax, y_t ymin, y_t ymax,
               ap_uint<CENT_W> xc, ap_uint<CENT_W> yc, RemcPart& rm) {
    if (!remc_origin(a, xc, yc, rm.org)) return false;
    rm.s = remc_scale(rm.org, xmin, xmax, ymin, ymax);
    if (!remc_gain(a, rm.org, rm.s, rm.g)) return false;
    raw_t raw[ORD1][ORD1];
    mus_t mu[ORD1][ORD1];
    raw_table(m, raw);
    raw[4][0] = m4.m40;
    raw[3][1] = m4.m31;
    raw[2][2] = m4.m22;
    raw[1][3] = m4.m13;
    raw[0][4] = m4.m04;
    remc_local(raw, REMC_ORDER, rm.org, rm.s, mu);
    remc_axis(mu, rm.g, rm.org, rm.axis);
    return true;
}

void remc_line(coef_t c, coef_t s, const RemcPart& rm, RemcLine& ln) {
    const RemcAxis& ax = rm.axis;
    const ap_int<LQ_W + LINE_W + 1> tx = ax.l[0][0] * s + ax.l[1][0] * c, ty = ax.l[0][1] * s + ax.l[1][1] * c;
    const ap_uint<LQ_W + LINE_W + 1> mx = magnitude(tx), my = magnitude(ty);
    const ap_uint<LQ_W + LINE_W + 1> ref = mx > my ? mx : my;
    const int k = bitlen_of(ref == 0 ? ap_uint<LQ_W + LINE_W + 1>(1) : ref) - N_BITS;
    const ap_int<NV_W> nx = shift_to<NV_W>(tx, k), ny = shift_to<NV_W>(ty, k);
    const ap_int<NV_W + WT_W + 1> kk = nx * ax.m1[0] + ny * ax.m1[1];
    const ap_int<AL_W> al = (ap_int<AL_W>(ax.m0 * nx) << G_FRAC) - kk * rm.g[0];
    const ap_int<AL_W> be = (ap_int<AL_W>(ax.m0 * ny) << G_FRAC) - kk * rm.g[1];
    const ap_int<GA0_W> ga = -(ap_int<GA0_W>(kk) << (G_FRAC + int(rm.s))) - al * rm.org.pu - be * rm.org.pv;
    const ap_uint<AL_W> ma = magnitude(al), mb = magnitude(be);
    const ap_uint<AL_W> big = ma > mb ? ma : mb;
    int t = bitlen_of(big == 0 ? ap_uint<AL_W>(1) : big) - (LINE_W - 1);
    if (t < 0) t = 0;  // cannot happen: |al| or |be| is about M0 2^56 (the model would fail)
    ln.al = al >> t;
    ln.be = be >> t;
    ln.ga = ga >> t;
    if (ln.al == 0) ln.al = 1;  // a horizontal line is tilted by one LSB so it crosses every row
}

// remc_sides: the runs split by every line at once, P (G < 0) = [xa, min(xb, q - (r == 0))] for al > 0 with
// K_y = -(be y + ga), D = al, or [max(xa, q + 1), xb] for al < 0 with K_y = be y + ga, D = -al
// (split_runs), q = K_y // D stepped from row to row (the rows of a part are contiguous); the raw
// moments of side P, Q = the part's minus P's, then remc_local and remc_weight for each side.
void remc_sides(const Run runs[MAX_RUNS], const y_t ys[MAX_RUNS], run_idx_t first, run_idx_t count, y_t ymin,
                const Moments& m, const RemcLine lines[N_LINES], const RemcPart& rm, RemcSide sides[N_LINES]) {
    RDda dda[N_LINES], step[N_LINES];
    ap_uint<LINE_W> d[N_LINES];
    bool low[N_LINES];  // al > 0: side P is the low-x end of each run
    Moments mp[N_LINES];
#pragma HLS ARRAY_PARTITION variable = dda type = complete
#pragma HLS ARRAY_PARTITION variable = step type = complete
#pragma HLS ARRAY_PARTITION variable = d type = complete
#pragma HLS ARRAY_PARTITION variable = low type = complete
#pragma HLS ARRAY_PARTITION variable = mp type = complete
SIDES_SETUP:
    for (int l = 0; l < N_LINES; l++) {
        const RemcLine& ln = lines[l];
        low[l] = ln.al > 0;
        d[l] = magnitude(ln.al);
        const ap_int<RK_W> g0 = ln.be * ymin + ln.ga;  // be y + ga at the part's first row
        dda[l] = rfloor_divmod(low[l] ? ap_int<RK_W>(-g0) : g0, d[l]);
        step[l] = rfloor_divmod(low[l] ? ap_int<RK_W>(ln.be) : ap_int<RK_W>(-ln.be), d[l]);
        clear(mp[l]);
    }
    y_t y = ymin;
SIDES:
    for (run_idx_t k = first; k < first + count; k++) {
#pragma HLS PIPELINE II = 1
        const Run run = runs[k];
        const y_t ry = ys[k];
        const bool next = ry != y;
        y = ry;
        for (int l = 0; l < N_LINES; l++) {
#pragma HLS UNROLL
            if (next) dda_down(dda[l], step[l], d[l]);  // K drops by be (al > 0) or -be
            const ap_int<RK_W> xa = run.xa, xb = run.xb;
            const ap_int<RK_W> p_end = dda[l].q - (dda[l].r == 0 ? 1 : 0), q_beg = dda[l].q + 1;
            const ap_int<RK_W> lo = low[l] ? xa : q_beg > xa ? q_beg : xa;
            const ap_int<RK_W> hi = low[l] ? (p_end < xb ? p_end : xb) : xb;
            if (hi >= lo) add_segment(mp[l], x_t(lo), x_t(hi), ry);  // inside [xa, xb] when not empty
        }
    }
SIDES_WEIGHT:
    for (int l = 0; l < N_LINES; l++) {
        raw_t rp[ORD1][ORD1], rq[ORD1][ORD1];
        mus_t up[ORD1][ORD1], uq[ORD1][ORD1];
        Moments mq;
        mq.m00 = m.m00 - mp[l].m00;
        mq.m10 = m.m10 - mp[l].m10;
        mq.m01 = m.m01 - mp[l].m01;
        mq.m20 = m.m20 - mp[l].m20;
        mq.m11 = m.m11 - mp[l].m11;
        mq.m02 = m.m02 - mp[l].m02;
        mq.m30 = m.m30 - mp[l].m30;
        mq.m21 = m.m21 - mp[l].m21;
        mq.m12 = m.m12 - mp[l].m12;
        mq.m03 = m.m03 - mp[l].m03;
        raw_table(mp[l], rp);
        raw_table(mq, rq);
        remc_local(rp, 3, rm.org, rm.s, up);
        remc_local(rq, 3, rm.org, rm.s, uq);
        ap_int<GG_W> gg[3];
        gain_products(rm.g, gg);
        RemcSide& sd = sides[l];
        sd.np = mp[l].m00;
        sd.nq = mq.m00;
        sd.mp = remc_weight(up, rm.g, gg, 0, 0);
        sd.m1p[0] = remc_weight(up, rm.g, gg, 1, 0);
        sd.m1p[1] = remc_weight(up, rm.g, gg, 0, 1);
        sd.mq = remc_weight(uq, rm.g, gg, 0, 0);
        sd.m1q[0] = remc_weight(uq, rm.g, gg, 1, 0);
        sd.m1q[1] = remc_weight(uq, rm.g, gg, 0, 1);
    }
}

// remc_choose: the first candidate whose sides both hold pixels and whose corrected areas differ by more
// than EQ_THR of their sum (0: none)
ap_uint<8> remc_choose(const RemcSide sides[N_LINES], ap_uint<LIRS_REG_ITER_LIMIT_WIDTH> iter_limit,
                       ap_uint<LIRS_REG_EQ_THR_WIDTH> eq_thr) {
    const int n_lines = iter_limit < 1 ? 1 : iter_limit > N_LINES ? N_LINES : int(iter_limit);
    ap_uint<8> used = 0;
REMC_CHOOSE:
    for (int l = 0; l < N_LINES; l++) {
        const RemcSide& sd = sides[l];
        const ap_uint<WT_W + 1> diff = magnitude(ap_int<WT_W + 1>(sd.mp - sd.mq));
        const ap_int<WT_W + Q_FRAC + 3> lhs = ap_int<WT_W + Q_FRAC + 3>(diff) << Q_FRAC;
        const ap_int<WT_W + Q_FRAC + 3> rhs = eq_thr * ap_int<WT_W + 1>(sd.mp + sd.mq);
        const bool both = sd.np >= 1 && sd.nq >= 1;
        if (used == 0 && l < n_lines && both && lhs > rhs) used = l + 1;
    }
    return used;
}

// remc_direction: the screen angle of L (m1_s M0 - m1 M_s), the smaller side by corrected area
RemcDir remc_direction(const RemcSide& sd, const RemcAxis& ax) {
    const bool q_small = sd.mq < sd.mp;
    const wt_t ms = q_small ? sd.mq : sd.mp;
    const wt_t sx = q_small ? sd.m1q[0] : sd.m1p[0], sy = q_small ? sd.m1q[1] : sd.m1p[1];
    const ap_int<KR_W> dx = sx * ax.m0 - ax.m1[0] * ms, dy = sy * ax.m0 - ax.m1[1] * ms;
    const ap_uint<KR_W> mx = magnitude(dx), my = magnitude(dy);
    const ap_uint<KR_W> ref = mx > my ? mx : my;
    const int k = bitlen_of(ref == 0 ? ap_uint<KR_W>(1) : ref) - K_BITS;
    const ap_int<K_BITS + 1> ux = shift_to<K_BITS + 1>(dx, k), uy = shift_to<K_BITS + 1>(dy, k);
    typedef ap_int<LQ_W + K_BITS + 3> v_t;
    const v_t vx = ax.l[0][0] * ux + ax.l[0][1] * uy;
    const v_t vy = -(ax.l[1][0] * ux + ax.l[1][1] * uy);  // screen y points up
    const ap_uint<LQ_W + K_BITS + 3> ax_ = magnitude(vx), ay = magnitude(vy);
    const int kv = norm_shift(ax_ > ay ? ax_ : ay);
    RemcDir out;
    out.angle = z_to_angle(cordic_vector(normalize(vx, kv), normalize(vy, kv)).z);
    out.small = q_small ? sd.nq : sd.np;
    out.large = q_small ? sd.np : sd.nq;
    return out;
}

// remc_centroid: u'(p) + 2^s L m1 / M0 with 16 fraction bits (floor), clamped to [0, 2^CENT_W)
void remc_centroid(const RemcPart& rm, ap_uint<CENT_W>& xc, ap_uint<CENT_W>& yc) {
    const RemcOrigin& o = rm.org;
    const ap_uint<WT_W> m0 = rm.axis.m0;  // > 0 (|e| <= 1/8)
    ap_int<DC_W> d[2];
CENTROID_D:
    for (int j = 0; j < 2; j++) {
        const ap_int<WT_W + XY + CENT_FRAC + 1> num = ap_int<WT_W + XY + CENT_FRAC + 1>(rm.axis.m1[j])
                                                      << (int(rm.s) + CENT_FRAC);
        d[j] = floor_div(num, m0);
    }
    const ap_uint<2 * W0_W> w02 = ap_uint<2 * W0_W>(o.w0) * o.w0;
    constexpr int UP = PERSP_FRAC - LIN_FRAC + CENT_FRAC;  // u'(p) = NU 2^-28 / (W0 2^-40)
    typedef ap_int<LT_W + DC_W + 14> l_t;                // L = Lt 2^12 / W0^2
    ap_uint<CENT_W> out[2];
CENTROID:
    for (int i = 0; i < 2; i++) {
        const ap_int<NU_W> num = i == 0 ? o.nu : o.nv;
        const ap_int<NU_W + UP + 1> c1 = floor_div(ap_int<NU_W + UP + 1>(num) << UP, o.w0);
        const l_t c2 = floor_div(l_t(o.lt[i][0] * d[0] + o.lt[i][1] * d[1]) << 12, w02);
        const ap_int<LT_W + DC_W + 15> c = c1 + c2;
        const ap_int<LT_W + DC_W + 15> top = (ap_int<LT_W + DC_W + 15>(1) << CENT_W) - 1;
        out[i] = c < 0 ? ap_uint<CENT_W>(0) : c > top ? ap_uint<CENT_W>(top) : ap_uint<CENT_W>(c);
    }
    xc = out[0];
    yc = out[1];
}

}  // namespace lirs
