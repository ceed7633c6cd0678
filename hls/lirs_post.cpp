// SPDX-License-Identifier: Apache-2.0
// Post-frame stage (SPEC.md section 4): line_table's bank, then for every closed frame part_label
// (lirs_parts.cpp) and for every kept part its moments, central_moments, centroid, axis_angle,
// line_setup, table_walk (overlap and run_split), direction, c21 and result_pack; in REMC builds the
// REMC stages of lirs_remc.cpp in between (SPEC 4.10).
#include "lirs_cordic.h"
#include "lirs_remc.h"
#include "lirs_stages.h"

namespace lirs {
namespace {

enum Event { EVENT_CLOSE_SOF, EVENT_CLOSE_EOL, EVENT_RESET, EVENT_END };

// The bound covers the tokens of one frame, the part carried over from the previous call and the
// control token that ends the call.
constexpr int STORE_MAX = MAX_RUNS + MAX_H + 3;

// line_table (3.3), the bank side: store runs and line ends until a frame closes.
Event line_table_store(hls::stream<Token>& tokens, Run runs[MAX_RUNS], run_idx_t rowend[MAX_H], run_idx_t& n,
                       h_t& lines) {
    static TablePart carry;  // the opened frame's part of the token that closed the previous frame
    static bool carry_valid;
    Event ev = EVENT_END;
STORE:
    for (int k = 0; k < STORE_MAX; k++) {
#pragma HLS PIPELINE II = 1
        TablePart p;
        bool by_sof = false;
        if (carry_valid) {
            p = carry;
            carry_valid = false;
        } else {
            const Token t = tokens.read();
            if (t.kind == TOKEN_RESET) {
                n = 0;
                lines = 0;
                ev = EVENT_RESET;
                break;
            }
            if (t.kind == TOKEN_END) break;
            by_sof = t.prev.close;
            p = by_sof ? t.prev : t.cur;
            carry = t.cur;
            carry_valid = by_sof && (t.cur.run || t.cur.eol || t.cur.close);
        }
        if (p.run) {
            runs[n].xa = p.xa;
            runs[n].xb = p.xb;
            n++;
        }
        if (p.eol) {
            rowend[lines] = n;
            lines++;
        }
        if (p.close) {
            ev = by_sof ? EVENT_CLOSE_SOF : EVENT_CLOSE_EOL;
            break;
        }
    }
    return ev;
}

// A kept part as the stages after part_label see it: its moments, box and runs (4.0).
struct Part {
    Moments m;
    Moments4 m4;  // REMC builds only
    x_t xmin, xmax;
    y_t ymin, ymax;
    run_idx_t first, n_runs;  // its span of the gathered runs
};

// sum_{x=0..t} x^p for p = 1, 2, 3 (all 0 for t = -1)
struct PowerSums {
    ap_uint<SW1> f1;
    ap_uint<SW2> f2;
    ap_uint<SW3> f3;
};

PowerSums faulhaber(ap_int<XW + 1> t) {
    PowerSums s;
    const ap_uint<XW + 1> u = t < 0 ? ap_uint<XW + 1>(0) : ap_uint<XW + 1>(t);
    s.f1 = (ap_uint<SW1 + 1>(u) * (u + 1)) >> 1;
    s.f2 = ap_uint<SW2 + 3>(ap_uint<SW1 + 1>(u) * (u + 1)) * (2 * u + 1) / 6;
    s.f3 = ap_uint<SW3>(s.f1) * s.f1;
    return s;
}

// the part's moments (4.0): m_pq += y^q s_p for each run, s_p = sum of x^p over the run; and its box.
// REMC builds add the fourth order (SPEC 4.10).
Part part_moments(const Run runs[MAX_RUNS], const y_t ys[MAX_RUNS], const PartSpan& span) {
    Part p;
    p.m.m00 = p.m.m10 = p.m.m01 = p.m.m20 = p.m.m11 = p.m.m02 = p.m.m30 = p.m.m21 = p.m.m12 = p.m.m03 = 0;
    p.m4.m40 = p.m4.m31 = p.m4.m22 = p.m4.m13 = p.m4.m04 = 0;
    p.xmin = p.xmax = p.ymin = p.ymax = 0;
    p.first = span.first;
    p.n_runs = span.count;
MOMENTS:
    for (run_idx_t k = span.first; k < span.first + span.count; k++) {
        const Run r = runs[k];
        const y_t y = ys[k];
        const ap_uint<2 * YW> y2 = ap_uint<2 * YW>(y) * y;
        const ap_uint<3 * YW> y3 = y2 * y;
        const PowerSums hi = faulhaber(r.xb), lo = faulhaber(ap_int<XW + 1>(r.xa) - 1);
        const ap_uint<SW0> s0 = r.xb - r.xa + 1;
        const ap_uint<SW1> s1 = hi.f1 - lo.f1;
        const ap_uint<SW2> s2 = hi.f2 - lo.f2;
        const ap_uint<SW3> s3 = hi.f3 - lo.f3;
        p.m.m00 += s0;
        p.m.m10 += s1;
        p.m.m20 += s2;
        p.m.m30 += s3;
        p.m.m01 += y * s0;
        p.m.m11 += y * s1;
        p.m.m21 += y * s2;
        p.m.m02 += y2 * s0;
        p.m.m12 += y2 * s1;
        p.m.m03 += y3 * s0;
        if (REMC) remc_moments(p.m4, r.xa, r.xb, y, s0, s1, s2, s3);
        if (k == span.first || r.xa < p.xmin) p.xmin = r.xa;
        if (k == span.first || r.xb > p.xmax) p.xmax = r.xb;
        if (k == span.first) p.ymin = y;
        p.ymax = y;
    }
    return p;
}

// the part's line ends in the gathered runs, for lines 0 .. ymax (lines before ymin are empty)
void part_rows(const y_t ys[MAX_RUNS], const Part& p, run_idx_t rowend[MAX_H]) {
    run_idx_t k = p.first;
ROWS:
    for (int y = 0; y <= int(p.ymax); y++) {
        while (k != p.first + p.n_runs && ys[k] <= y) k++;
        rowend[y] = k;
    }
}

struct Central {
    ap_int<M2_W> a, b, c, t;
    ap_int<M3_W> re, im;
};

// central_moments (4.1): N^2 times the central moments, exact
Central central_moments(const Moments& m) {
    const n_t n = m.m00;
    Central r;
    r.a = n * m.m20 - m.m10 * m.m10;
    r.b = n * m.m11 - m.m10 * m.m01;
    r.c = n * m.m02 - m.m01 * m.m01;
    r.t = r.a + r.c;
    const ap_uint<2 * MW01 + 1> s2 = m.m10 * m.m10 + m.m01 * m.m01;
    const ap_uint<2 * NW> nn = n * n;
    r.re = nn * (m.m30 + m.m12) - n * (3 * m.m10 * m.m20 + 2 * m.m01 * m.m11 + m.m10 * m.m02) + 2 * m.m10 * s2;
    r.im = nn * (m.m21 + m.m03) - n * (2 * m.m10 * m.m11 + m.m01 * m.m20 + 3 * m.m01 * m.m02) + 2 * m.m01 * s2;
    return r;
}

struct Centroid {
    ap_uint<CENT_W> xc, yc;
    ap_uint<XW + 2> cx2;  // the doubled centre of the symmetry grid
    ap_uint<YW + 2> cy2;
};

// (m1 * 2^17 + N) // (2N): m1 / N rounded half up to CENT_FRAC bits
template <int W>
ap_uint<CENT_W> fix_centre(ap_uint<W> m1, n_t n) {
    const ap_uint<W + CENT_FRAC + 2> num = (ap_uint<W + CENT_FRAC + 2>(m1) << (CENT_FRAC + 1)) + n;
    return num / (ap_uint<NW + 1>(n) << 1);
}

// centroid (4.2)
Centroid centroid(const Moments& m) {
    Centroid c;
    c.xc = fix_centre(m.m10, m.m00);
    c.yc = fix_centre(m.m01, m.m00);
    c.cx2 = (c.xc + (1 << (CENT_FRAC - 2))) >> (CENT_FRAC - 1);
    c.cy2 = (c.yc + (1 << (CENT_FRAC - 2))) >> (CENT_FRAC - 1);
    return c;
}

struct Axis {
    ap_uint<ANGLE_W - 1> axis;
    bool isotropic;
};

// axis_angle (4.3): 2 theta = atan2(-2B, A - C) in screen coordinates, and the isotropy test; on
// central_moments' A, B, C, T, or remc_axis' (4.10)
Axis axis_angle(ap_int<AXIS_W> a, ap_int<AXIS_W> b, ap_int<AXIS_W> c, ap_int<AXIS_W> t_in,
                ap_uint<LIRS_REG_ISO_THR_WIDTH> iso_thr) {
    const int k = norm_shift(ap_uint<AXIS_W>(t_in));
    const ap_int<AXIS_W> amc = a - c;  // |A - C| <= T and |2B| <= T
    const ap_int<AXIS_W> b2 = -2 * b;
    const Vec v = cordic_vector(normalize(amc, k), normalize(b2, k));
    const norm_t t = normalize(t_in, k);
    Axis ax;
    ax.axis = z_to_axis(v.z);
    const ap_uint<48> lhs = ap_uint<48>(v.mag) << Q_FRAC;
    const ap_uint<48> rhs = iso_thr * ((ap_uint<48>(t) * CORDIC_KQ) >> 16);
    ax.isotropic = lhs <= rhs;
    return ax;
}

struct LineCoef {
    coef_t c, s;
    d_t d;  // D = S N
};

// line_setup (4.4), for all N_LINES lanes; ITER_LIMIT only limits which lanes direction may use
void line_setup(ap_uint<ANGLE_W - 1> axis, angle_t alpha, n_t n, LineCoef lines[N_LINES]) {
    angle_t phi = axis;
SETUP:
    for (int i = 0; i < N_LINES; i++) {
        phi += alpha;
        Coef cs = cordic_rotate(z_t(phi) << (Z_W - ANGLE_W));
        if (cs.s < 0) {  // the same line; the two sides swap names
            cs.c = -cs.c;
            cs.s = -cs.s;
        }
        if (cs.s == 0) cs.s = 1;  // tilt a horizontal line so that it crosses every row
        lines[i].c = cs.c;
        lines[i].s = cs.s;
        lines[i].d = d_t(cs.s) * n;
    }
}

struct Split {
    n_t np, nq;
    ap_uint<MW10> xp, xq;
    ap_uint<MW01> yp, yq;
};

// q = K // D and r = K - q D of the row being walked
struct Dda {
    q_t q;
    d_t r;
};

template <int W>
Dda floor_divmod(ap_int<W> k, d_t d) {
    const ap_uint<W> mag = magnitude(k);
    const ap_uint<W> qu = mag / d;
    const d_t ru = mag - qu * d;
    Dda out;
    if (k >= 0) {
        out.q = qu;
        out.r = ru;
    } else if (ru == 0) {
        out.q = -q_t(qu);
        out.r = 0;
    } else {
        out.q = -q_t(qu) - 1;
        out.r = d - ru;
    }
    return out;
}


// y -> y - 1: K grows by N C
void dda_up(Dda& s, const Dda& step, d_t d) {
    const ap_uint<D_W + 1> r = ap_uint<D_W + 1>(s.r) + step.r;
    if (r >= d) {
        s.r = r - d;
        s.q = s.q + step.q + 1;
    } else {
        s.r = r;
        s.q = s.q + step.q;
    }
}

// run_split (4.5): P part [xa, min(xb, q - (r == 0))], Q part [max(xa, q + 1), xb] of a run in row y
void run_split(const Run& run, y_t y, const Dda& s, Split& sp) {
    const ap_int<Q_W + 1> xa = run.xa, xb = run.xb;
    const ap_int<Q_W + 1> p_end = s.q - (s.r == 0 ? 1 : 0), q_beg = s.q + 1;
    const ap_int<Q_W + 1> hi_p = p_end < xb ? p_end : xb;
    const ap_int<Q_W + 1> lo_q = q_beg > xa ? q_beg : xa;
    const ap_uint<XW + 1> np = hi_p >= xa ? ap_uint<XW + 1>(hi_p - xa + 1) : ap_uint<XW + 1>(0);
    const ap_uint<XW + 1> nq = xb >= lo_q ? ap_uint<XW + 1>(xb - lo_q + 1) : ap_uint<XW + 1>(0);
    const x_t hp = hi_p, lq = lo_q;  // inside [xa, xb] whenever the part is not empty
    sp.np += np;
    sp.xp += ((ap_uint<XW + 1>(run.xa) + hp) * np) >> 1;
    sp.yp += y * np;
    sp.nq += nq;
    sp.xq += ((ap_uint<XW + 1>(lq) + run.xb) * nq) >> 1;
    sp.yq += y * nq;
}

constexpr int WALK_MAX = 2 * MAX_RUNS + MAX_H + 1;

// table_walk (4.5): rows in pairs (lo, hi), lo + hi = cy2, outward from the centre. Each step either
// moves to the next pair or takes one run: the one of row lo, or of row hi mirrored, that ends first.
// That merge counts the overlap of row lo with the mirror of row hi, and every run taken is split by
// every candidate line with q, r stepped from row to row (a DDA).
void table_walk(const Run runs[MAX_RUNS], const run_idx_t rowend[MAX_H], const Part& p, const Centroid& ce,
                const LineCoef lines[N_LINES], n_t& overlap, Split sp[N_LINES]) {
    const n_t n = p.m.m00;
    ap_int<YW + 3> lo = ce.cy2 >> 1, hi = ce.cy2 - (ce.cy2 >> 1);
    Dda dlo[N_LINES], dhi[N_LINES], step[N_LINES];
#pragma HLS ARRAY_PARTITION variable = dlo type = complete
#pragma HLS ARRAY_PARTITION variable = dhi type = complete
#pragma HLS ARRAY_PARTITION variable = step type = complete
WALK_SETUP:
    for (int l = 0; l < N_LINES; l++) {
        const ap_int<K_W> k = lines[l].s * p.m.m10 + lines[l].c * (p.m.m01 - n * lo);
        dlo[l] = floor_divmod(k, lines[l].d);
        step[l] = floor_divmod(ap_int<NW + LINE_W + 1>(n * lines[l].c), lines[l].d);
        dhi[l] = dlo[l];
        if (hi != lo) dda_down(dhi[l], step[l], lines[l].d);
        sp[l].np = sp[l].nq = 0;
        sp[l].xp = sp[l].xq = 0;
        sp[l].yp = sp[l].yq = 0;
    }
    // row lo: runs [lo_beg, i_end), taken upwards from i; row hi: runs [j_beg, hi_end), downwards from j - 1
    run_idx_t lo_beg = lo == 0 ? p.first : rowend[lo - 1], i = lo_beg, i_end = rowend[lo];
    run_idx_t j_beg = hi == 0 ? p.first : rowend[hi - 1], hi_end = rowend[hi], j = hi_end;
    n_t ov = 0;
WALK:
    for (int k = 0; k < WALK_MAX; k++) {
#pragma HLS PIPELINE II = 1
        const bool has_i = i != i_end, has_j = j != j_beg;
        if (!has_i && !has_j) {
            if (lo <= p.ymin && hi >= p.ymax) break;
            lo--;
            hi++;
            if (lo >= p.ymin) {  // row lo ends where the previous one began
                i_end = lo_beg;
                lo_beg = lo == 0 ? p.first : rowend[lo - 1];
                i = lo_beg;
            }
            if (hi <= p.ymax) {  // row hi begins where the previous one ended
                j_beg = hi_end;
                hi_end = rowend[hi];
                j = hi_end;
            }
            for (int l = 0; l < N_LINES; l++) {
#pragma HLS UNROLL
                dda_up(dlo[l], step[l], lines[l].d);
                dda_down(dhi[l], step[l], lines[l].d);
            }
        } else {
            const Run a = runs[has_i ? i : run_idx_t(0)];
            const Run b = runs[has_j ? run_idx_t(j - 1) : run_idx_t(0)];
            const ap_int<XW + 3> b_lo = ce.cx2 - b.xb, b_hi = ce.cx2 - b.xa;  // b mirrored into row lo
            if (has_i && has_j) {
                const ap_int<XW + 3> from = a.xa > b_lo ? ap_int<XW + 3>(a.xa) : b_lo;
                const ap_int<XW + 3> to = a.xb < b_hi ? ap_int<XW + 3>(a.xb) : b_hi;
                if (to >= from) ov += ap_uint<XW + 2>(to - from + 1) << (lo == hi ? 0 : 1);
            }
            if (has_i && (!has_j || a.xb <= b_hi)) {
                for (int l = 0; l < N_LINES; l++) {
#pragma HLS UNROLL
                    run_split(a, lo, dlo[l], sp[l]);
                }
                i++;
            } else {
                for (int l = 0; l < N_LINES; l++) {
#pragma HLS UNROLL
                    if (lo != hi) run_split(b, hi, dhi[l], sp[l]);  // the centre row pairs with itself
                }
                j--;
            }
        }
    }
    overlap = ov;
}

struct Dir {
    angle_t angle;
    n_t small, large;
};

// direction (4.6): the screen angle from the centroid to the smaller side's centroid
Dir direction(const Split& sp, const Moments& m) {
    const bool q_small = sp.nq < sp.np;
    const n_t ns = q_small ? sp.nq : sp.np;
    const ap_uint<MW10> xs = q_small ? sp.xq : sp.xp;
    const ap_uint<MW01> ys = q_small ? sp.yq : sp.yp;
    const n_t n = m.m00;
    const ap_int<DIR_W> dx = n * xs - ns * m.m10;
    const ap_int<DIR_W> dy = ns * m.m01 - n * ys;  // screen y points up
    const ap_uint<DIR_W> ax = magnitude(dx), ay = magnitude(dy);
    const int k = norm_shift(ax > ay ? ax : ay);
    Dir d;
    d.angle = z_to_angle(cordic_vector(normalize(dx, k), normalize(dy, k)).z);
    d.small = ns;
    d.large = q_small ? sp.np : sp.nq;
    return d;
}

// direction (4.6): the first candidate whose sides both exist and differ by more than EQ_THR * N (0: none)
ap_uint<8> choose_line(const Split sp[N_LINES], ap_uint<LIRS_REG_ITER_LIMIT_WIDTH> iter_limit, n_t n,
                       ap_uint<LIRS_REG_EQ_THR_WIDTH> eq_thr) {
    const int n_lines = iter_limit < 1 ? 1 : iter_limit > N_LINES ? N_LINES : int(iter_limit);
    ap_uint<8> used = 0;
CHOOSE:
    for (int l = 0; l < N_LINES; l++) {
        const n_t diff = sp[l].np > sp[l].nq ? n_t(sp[l].np - sp[l].nq) : n_t(sp[l].nq - sp[l].np);
        const bool both = sp[l].np >= 1 && sp[l].nq >= 1;
        if (used == 0 && l < n_lines && both && (ap_uint<NW + Q_FRAC>(diff) << Q_FRAC) > eq_thr * n) used = l + 1;
    }
    return used;
}

// c21 (4.7): the screen angle of (mu30 + mu12) - i (mu21 + mu03)
angle_t c21(const Central& cm) {
    const ap_int<M3_W> re = cm.re, im = -cm.im;
    const ap_uint<M3_W> mag_re = magnitude(re), mag_im = magnitude(im);
    const int k = norm_shift(mag_re > mag_im ? mag_re : mag_im);
    return z_to_angle(cordic_vector(normalize(re, k), normalize(im, k)).z);
}

struct Record {
    ap_uint<LIRS_FIELD_FLAGS_WIDTH> flags;
    ap_uint<LIRS_FIELD_FRAME_ID_WIDTH> frame_id;
    ap_uint<LIRS_FIELD_WIDTH_WIDTH> width;
    ap_uint<LIRS_FIELD_HEIGHT_WIDTH> height;
    ap_uint<LIRS_FIELD_N_USED_WIDTH> n_used;
    ap_uint<LIRS_FIELD_N_RUNS_WIDTH> n_runs;
    Moments m;
    ap_uint<LIRS_FIELD_XMIN_WIDTH> xmin, xmax;
    ap_uint<LIRS_FIELD_YMIN_WIDTH> ymin, ymax;
    ap_uint<LIRS_FIELD_XC_WIDTH> xc, yc;
    ap_uint<LIRS_FIELD_AXIS_WIDTH> axis, direction, rotation, c21;
    ap_uint<LIRS_FIELD_OVERLAP_WIDTH> overlap;
    ap_uint<LIRS_FIELD_AREA_SMALL_WIDTH> area_small, area_large;
    ap_uint<LIRS_FIELD_PART_WIDTH> part;
    ap_uint<LIRS_FIELD_PARTS_WIDTH> parts;
    ap_uint<LIRS_FIELD_SPECKS_WIDTH> specks;
    ap_uint<LIRS_FIELD_PARTS_DROPPED_WIDTH> parts_dropped;
};

template <int W>
void put(ap_uint<32> w[LIRS_RECORD_WORDS], int word, int lsb, ap_uint<W> v) {
PUT:
    for (int k = 0; k * 32 < W; k++) {  // fields are inside one word or word-aligned
#pragma HLS UNROLL
        const int lo = 32 * k, hi = (W < lo + 32 ? W : lo + 32) - 1;
        w[word + k].range(lsb + hi - lo, lsb) = v.range(hi, lo);
    }
}

#define LIRS_PUT(w, NAME, value) \
    put<LIRS_FIELD_##NAME##_WIDTH>(w, LIRS_FIELD_##NAME##_WORD, LIRS_FIELD_##NAME##_LSB, value)

// result_pack (4.9): the record words of lirs_layout.h, tlast on the last one
void result_pack(const Record& r, hls::stream<result_word>& result) {
    ap_uint<32> w[LIRS_RECORD_WORDS];
#pragma HLS ARRAY_PARTITION variable = w type = complete
CLEAR:
    for (int k = 0; k < LIRS_RECORD_WORDS; k++) {
#pragma HLS UNROLL
        w[k] = 0;
    }
    LIRS_PUT(w, FLAGS, r.flags);
    LIRS_PUT(w, FRAME_ID, r.frame_id);
    LIRS_PUT(w, WIDTH, r.width);
    LIRS_PUT(w, HEIGHT, r.height);
    LIRS_PUT(w, N_USED, r.n_used);
    LIRS_PUT(w, N_RUNS, r.n_runs);
    LIRS_PUT(w, M00, r.m.m00);
    LIRS_PUT(w, M10, r.m.m10);
    LIRS_PUT(w, M01, r.m.m01);
    LIRS_PUT(w, M20, r.m.m20);
    LIRS_PUT(w, M11, r.m.m11);
    LIRS_PUT(w, M02, r.m.m02);
    LIRS_PUT(w, M30, r.m.m30);
    LIRS_PUT(w, M21, r.m.m21);
    LIRS_PUT(w, M12, r.m.m12);
    LIRS_PUT(w, M03, r.m.m03);
    LIRS_PUT(w, XMIN, r.xmin);
    LIRS_PUT(w, XMAX, r.xmax);
    LIRS_PUT(w, YMIN, r.ymin);
    LIRS_PUT(w, YMAX, r.ymax);
    LIRS_PUT(w, XC, r.xc);
    LIRS_PUT(w, YC, r.yc);
    LIRS_PUT(w, AXIS, r.axis);
    LIRS_PUT(w, DIRECTION, r.direction);
    LIRS_PUT(w, ROTATION, r.rotation);
    LIRS_PUT(w, C21, r.c21);
    LIRS_PUT(w, OVERLAP, r.overlap);
    LIRS_PUT(w, AREA_SMALL, r.area_small);
    LIRS_PUT(w, AREA_LARGE, r.area_large);
    LIRS_PUT(w, PART, r.part);
    LIRS_PUT(w, PARTS, r.parts);
    LIRS_PUT(w, SPECKS, r.specks);
    LIRS_PUT(w, PARTS_DROPPED, r.parts_dropped);
SEND:
    for (int k = 0; k < LIRS_RECORD_WORDS; k++) {
#pragma HLS PIPELINE II = 1
        result_word o;
        o.data = w[k];
        o.keep = -1;
        o.strb = -1;
        o.last = k == LIRS_RECORD_WORDS - 1;
        result.write(o);
    }
}

// 4.1-4.9 for one kept part (k of parts.count), or the empty record of a frame that keeps none
void post_part(const Frame& f, const Parts& parts, int k, const Run runs[MAX_RUNS], const y_t ys[MAX_RUNS],
               hls::stream<result_word>& result) {
    static run_idx_t rowend[MAX_H];
    PartSpan none;
    none.first = none.count = 0;
    none.cut = false;
    const PartSpan& span = parts.count == 0 ? none : parts.span[k];
    const Part p = part_moments(runs, ys, span);
    Record r;
    r.flags = f.flags;
    if (parts.dropped != 0) r.flags[LIRS_FLAG_PARTS_FULL] = 1;
    if (span.cut) r.flags[LIRS_FLAG_TABLE_FULL] = 1;
    r.frame_id = f.id;
    r.width = f.width;
    r.height = f.height;
    r.n_used = 0;
    r.n_runs = p.n_runs;
    r.m = p.m;
    r.part = k;
    r.parts = parts.count;
    r.specks = parts.specks;
    r.parts_dropped = parts.dropped;
    r.xmin = r.xmax = r.ymin = r.ymax = 0;
    r.xc = r.yc = 0;
    r.axis = r.direction = r.rotation = r.c21 = 0;
    r.overlap = r.area_small = r.area_large = 0;
    const n_t n = p.m.m00;
    RemcMatrix a;
    const bool remc_on = REMC && remc_matrix(f.regs, a);  // a REMC build, and not the identity
    if (n < f.regs.min_area) r.flags[LIRS_FLAG_TOO_SMALL] = 1;
    if (n == 0) {
        r.flags[LIRS_FLAG_EMPTY] = 1;
    } else {
        r.xmin = p.xmin;
        r.xmax = p.xmax;
        r.ymin = p.ymin;
        r.ymax = p.ymax;
        if (p.xmin == 0 || p.ymin == 0 || p.xmax + 1 == f.width || p.ymax + 1 == f.height)
            r.flags[LIRS_FLAG_BORDER] = 1;
        const Central cm = central_moments(p.m);
        const Centroid ce = centroid(p.m);
        // REMC (4.10): the part in corrected coordinates, unless it lies beyond the correction's range
        RemcPart rm;
        const bool corrected =
            remc_on && remc_part(a, p.m, p.m4, p.xmin, p.xmax, p.ymin, p.ymax, ce.xc, ce.yc, rm);
        if (remc_on && !corrected) r.flags[LIRS_FLAG_REMC_RANGE] = 1;
        ap_int<AXIS_W> sa = cm.a, sb = cm.b, sc = cm.c, st = cm.t;  // one axis_angle for both
        if (corrected) {
            sa = rm.axis.a;
            sb = rm.axis.b;
            sc = rm.axis.c;
            st = rm.axis.t;
        }
        const Axis ax = axis_angle(sa, sb, sc, st, f.regs.iso_thr);
        LineCoef lines[N_LINES];
#pragma HLS ARRAY_PARTITION variable = lines type = complete
        line_setup(ax.axis, f.regs.alpha, n, lines);
        ap_uint<CENT_W> xc = ce.xc, yc = ce.yc;
        if (corrected) remc_centroid(rm, xc, yc);
        r.xc = xc;
        r.yc = yc;
        r.axis = ax.axis;
        r.c21 = c21(cm);
        if (ax.isotropic) r.flags[LIRS_FLAG_ISOTROPIC] = 1;
        r.direction = ax.axis;
        r.rotation = ap_uint<ANGLE_W - 1>(ax.axis - f.regs.ref_angle);  // modulo 180 degrees
        if (!span.cut) {
            n_t ov;
            Split sp[N_LINES];
#pragma HLS ARRAY_PARTITION variable = sp type = complete
            part_rows(ys, p, rowend);
            table_walk(runs, rowend, p, ce, lines, ov, sp);
            RemcSide sides[N_LINES];  // the sides of the corrected lines
#pragma HLS ARRAY_PARTITION variable = sides type = complete
            ap_uint<8> used;
            if (corrected) {
                RemcLine rl[N_LINES];
#pragma HLS ARRAY_PARTITION variable = rl type = complete
            REMC_LINES:
                for (int l = 0; l < N_LINES; l++) remc_line(lines[l].c, lines[l].s, rm, rl[l]);
                remc_sides(runs, ys, p.first, p.n_runs, p.ymin, p.m, rl, rm, sides);
                used = remc_choose(sides, f.regs.iter_limit, f.regs.eq_thr);
            } else {
                used = choose_line(sp, f.regs.iter_limit, n, f.regs.eq_thr);
            }
            const bool centro = (ap_uint<NW + Q_FRAC>(ov) << Q_FRAC) >= f.regs.cs_thr * n;
            r.overlap = ov;
            r.n_used = used;
            if (centro) r.flags[LIRS_FLAG_CENTROSYMMETRIC] = 1;
            if (used != 0) {
                Dir d;
                if (corrected) {
                    const RemcDir rd = remc_direction(sides[used - 1], rm.axis);
                    d.angle = rd.angle;
                    d.small = rd.small;
                    d.large = rd.large;
                } else {
                    d = direction(sp[used - 1], p.m);
                }
                r.area_small = d.small;
                r.area_large = d.large;
                if (!centro) {
                    r.direction = d.angle;
                    r.rotation = angle_t(d.angle - f.regs.ref_angle);
                }
            } else if (!centro) {
                r.flags[LIRS_FLAG_NO_SPLIT] = 1;
            }
        }
    }
    result_pack(r, result);
}

}  // namespace

void post_stage(hls::stream<Token>& tokens, hls::stream<Frame>& closed_sof, hls::stream<Frame>& closed_eol,
                hls::stream<result_word>& result, ap_uint<32> n_beats, ap_uint<32>& frames) {
    static Run runs[MAX_RUNS];
    static run_idx_t rowend[MAX_H];
    static Run part_runs[MAX_RUNS];  // part_label's gathered runs, part after part, and their lines
    static y_t part_y[MAX_RUNS];
#pragma HLS BIND_STORAGE variable = runs type = ram_2p impl = bram
#pragma HLS BIND_STORAGE variable = rowend type = ram_2p impl = bram
    static run_idx_t n;       // runs stored for the frame being streamed
    static h_t lines;         // its processed lines
    static ap_uint<32> count; // records since reset
    // Events of an invocation: at most one close per SOF beat plus the frame open at its start, a reset
    // and the end. A host that invokes the core once per frame sees two.
EVENTS:
    for (ap_uint<34> k = 0; k < ap_uint<34>(n_beats) + 3; k++) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 2
        const Event ev = line_table_store(tokens, runs, rowend, n, lines);
        if (ev == EVENT_END) break;
        if (ev == EVENT_RESET) {
            count = 0;
            continue;
        }
        const Frame f = ev == EVENT_CLOSE_SOF ? closed_sof.read() : closed_eol.read();
        Parts parts;
        part_label(runs, rowend, lines, f, parts, part_runs, part_y);
    PARTS:
        for (int k = 0; k < (parts.count == 0 ? 1 : int(parts.count)); k++) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = MAX_PARTS
            post_part(f, parts, k, part_runs, part_y, result);
            count++;
        }
        n = 0;
        lines = 0;
    }
    frames = count;
}

}  // namespace lirs
