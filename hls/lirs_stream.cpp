// SPDX-License-Identifier: Apache-2.0
// Streaming stage (SPEC.md section 3): frame_ctrl, binarize and the run side of line_table, one beat per
// clock. Runs and line ends go to the post-frame stage as tokens, closed frames as Frame.
#include "lirs_stages.h"

namespace lirs {
namespace {

// The line being streamed.
struct Line {
    len_t x;                  // beats of the line so far, saturating
    bool in_run;
    x_t xa;                   // first pixel of the open run
};

// The frame being streamed; f accumulates what the post-frame stage receives.
struct Open {
    bool open;
    Frame f;
    len_t y;                  // lines so far, saturating
    len_t w_ref;              // saturated length of the first complete line
    bool w_ref_ok;
};

struct State {
    Open fr;
    Line line;
    ap_uint<16> next_id;
    bool no_sof;              // beats were dropped outside a frame: flag for the next frame
    ap_uint<32> dropped;
};

void clear_line(Line& l) {
    l.x = 0;
    l.in_run = false;
    l.xa = 0;
}

TablePart no_events() {
    TablePart p;
    p.run = p.eol = p.close = false;
    p.xa = 0;
    p.xb = 0;
    return p;
}

bool has_events(const TablePart& p) { return p.run || p.eol || p.close; }

len_t sat_inc(len_t v) { return v == len_t(~len_t(0)) ? v : len_t(v + 1); }

// binarize (3.2)
bool binarize(ap_uint<8> g, const Regs& r) { return (g >= r.threshold) != (r.ctrl[0] == 1); }

// line_table (3.3): the open run ends at xb; it is sent while the table has room
void end_run(Open& fr, Line& l, x_t xb, TablePart& out) {
    l.in_run = false;
    if (fr.f.n_runs == MAX_RUNS) {
        if (!fr.f.flags[LIRS_FLAG_RUNS_FULL]) fr.f.y_f = fr.y;
        fr.f.flags[LIRS_FLAG_RUNS_FULL] = 1;
        return;
    }
    fr.f.n_runs++;
    out.run = true;
    out.xa = l.xa;
    out.xb = xb;
}

// frame_ctrl step 3 (3.1) with binarize and line_table for pixel (x, y)
void pixel(Open& fr, Line& l, ap_uint<8> g, TablePart& out) {
    const bool in_h = fr.y < MAX_H;
    const len_t lim = fr.w_ref_ok && fr.w_ref < MAX_W ? fr.w_ref : len_t(MAX_W);
    if (l.x >= MAX_W || !in_h) fr.f.flags[LIRS_FLAG_OVERSIZE] = 1;
    const bool part = l.x < lim && in_h && binarize(g, fr.f.regs);
    if (l.in_run && !part) end_run(fr, l, l.x - 1, out);
    if (part && !l.in_run) {
        l.in_run = true;
        l.xa = l.x;
    }
    l.x = sat_inc(l.x);
}

// frame_ctrl step 4: the line ends with length x; a cut line (frame closed inside it) is a bad line
void end_line(Open& fr, Line& l, TablePart& out, bool cut) {
    if (l.in_run) end_run(fr, l, l.x - 1, out);
    if (cut || (fr.w_ref_ok && l.x != fr.w_ref)) fr.f.flags[LIRS_FLAG_BAD_LINE] = 1;
    if (!cut && !fr.w_ref_ok) {
        fr.w_ref = l.x;
        fr.w_ref_ok = true;
    }
    if (fr.y < MAX_H) out.eol = true;
    fr.y = sat_inc(fr.y);
    clear_line(l);
}

// 3.1.1: close the open frame; returns what the post-frame stage needs
Frame close_frame(Open& fr, Line& l, TablePart& out, bool by_sof) {
    const len_t cut = l.x;
    if (cut != 0) end_line(fr, l, out, true);
    if (by_sof && fr.f.regs.frame_h != 0) fr.f.flags[LIRS_FLAG_TRUNCATED] = 1;
    const len_t w = fr.w_ref_ok ? fr.w_ref : cut;
    fr.f.width = w < MAX_W ? w : len_t(MAX_W);
    fr.f.height = fr.y < MAX_H ? fr.y : len_t(MAX_H);
    out.close = true;
    fr.open = false;
    return fr.f;
}

// frame_ctrl step 1: a SOF beat opens a frame with the registers latched now
void open_frame(State& st, const Regs& live) {
    Open& fr = st.fr;
    fr.open = true;
    fr.f.regs = live;
    fr.f.id = st.next_id++;
    fr.f.flags = 0;
    fr.f.flags[LIRS_FLAG_NO_SOF] = st.no_sof;
    st.no_sof = false;
    fr.f.width = 0;
    fr.f.height = 0;
    fr.f.n_runs = 0;
    fr.f.y_f = 0;
    fr.y = 0;
    fr.w_ref = 0;
    fr.w_ref_ok = false;
    clear_line(st.line);
}

void frame_ctrl(const video_beat& beat, const Regs& live, State& st, hls::stream<Token>& tokens,
                hls::stream<Frame>& closed_sof, hls::stream<Frame>& closed_eol) {
    Token t;
    t.kind = TOKEN_BEAT;
    t.prev = no_events();
    t.cur = no_events();
    if (beat.user && st.fr.open) closed_sof.write(close_frame(st.fr, st.line, t.prev, true));
    if (beat.user) open_frame(st, live);
    if (!st.fr.open) {  // step 2: a beat outside any frame
        st.dropped++;
        st.no_sof = true;
    } else {
        pixel(st.fr, st.line, beat.data, t.cur);
        if (beat.last) {
            end_line(st.fr, st.line, t.cur, false);
            const ap_uint<LIRS_REG_FRAME_H_WIDTH> fh = st.fr.f.regs.frame_h;
            if (fh != 0 && st.fr.y == fh) closed_eol.write(close_frame(st.fr, st.line, t.cur, false));
        }
    }
    if (has_events(t.prev) || has_events(t.cur)) tokens.write(t);
}

constexpr int FRAME_BEATS = MAX_W * MAX_H;  // beats of the largest frame, for the trip-count report

Token control_token(TokenKind kind) {
    Token t;
    t.kind = kind;
    t.prev = no_events();
    t.cur = no_events();
    return t;
}

}  // namespace

void stream_stage(hls::stream<video_beat>& video, hls::stream<Token>& tokens, hls::stream<Frame>& closed_sof,
                  hls::stream<Frame>& closed_eol, ap_uint<LIRS_REG_CTRL_WIDTH> ctrl,
                  ap_uint<LIRS_REG_THRESHOLD_WIDTH> threshold, ap_uint<LIRS_REG_FRAME_H_WIDTH> frame_h,
                  ap_uint<LIRS_REG_ALPHA_WIDTH> alpha, ap_uint<LIRS_REG_ITER_LIMIT_WIDTH> iter_limit,
                  ap_uint<LIRS_REG_EQ_THR_WIDTH> eq_thr, ap_uint<LIRS_REG_CS_THR_WIDTH> cs_thr,
                  ap_uint<LIRS_REG_ISO_THR_WIDTH> iso_thr, ap_uint<LIRS_REG_MIN_AREA_WIDTH> min_area,
                  ap_uint<LIRS_REG_REF_ANGLE_WIDTH> ref_angle, ap_uint<LIRS_REG_MIN_BLOB_WIDTH> min_blob,
                  LIRS_REMC_ARGS
                  ap_uint<32> n_beats, ap_uint<1> soft_reset, ap_uint<32>& id, ap_uint<32>& config,
                  ap_uint<32>& capacity, ap_uint<32>& dropped, ap_uint<LIRS_REG_STATUS_WIDTH>& status) {
    static State st;  // all zero at power-up: the reset state
    const Regs live = {ctrl,   threshold, frame_h,  alpha,     iter_limit, eq_thr,
                       cs_thr, iso_thr,   min_area, ref_angle, min_blob,
#if LIRS_REMC
                       {remc_a11, remc_a12, remc_a13, remc_a21, remc_a22, remc_a23, remc_a31, remc_a32}
#endif
    };
    if (soft_reset) {
        st.fr.open = false;
        st.next_id = 0;
        st.no_sof = false;
        st.dropped = 0;
        tokens.write(control_token(TOKEN_RESET));
    }
BEATS:
    for (ap_uint<32> i = 0; i < n_beats; i++) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = FRAME_BEATS
        frame_ctrl(video.read(), live, st, tokens, closed_sof, closed_eol);
    }
    tokens.write(control_token(TOKEN_END));
    id = LIRS_REG_ID_RESET;
    config = ap_uint<32>(XW) | ap_uint<32>(YW) << 4 | ap_uint<32>(RW) << 8 | ap_uint<32>(N_LINES) << 16 |
             ap_uint<32>(LIRS_LAYOUT_VERSION) << 24;
    capacity = ap_uint<32>(MAX_PARTS) | ap_uint<32>(REMC) << 8 | ap_uint<32>(MAX_RUNS) << 16;
    dropped = st.dropped;
    status = st.fr.open ? 1 : 0;  // bit 1 (post-frame busy) reads 0: the invocation ends with the engine idle
}

}  // namespace lirs
