// SPDX-License-Identifier: Apache-2.0
// What the streaming stage hands to the post-frame stage: the channels of the top-level DATAFLOW.
#ifndef LIRS_STAGES_H
#define LIRS_STAGES_H

#include "lirs_core.h"

namespace lirs {

// The REMC correction matrix (SPEC 4.10, 6.1; REMC builds only): the eight coefficient registers as
// written, signed 32-bit values.
struct RemcRegs {
    ap_uint<LIRS_REG_REMC_A11_WIDTH> a11, a12, a13, a21, a22, a23, a31, a32;
};

// The rw registers of SPEC 6.1, as latched at a frame's SOF.
struct Regs {
    ap_uint<LIRS_REG_CTRL_WIDTH> ctrl;
    ap_uint<LIRS_REG_THRESHOLD_WIDTH> threshold;
    ap_uint<LIRS_REG_FRAME_H_WIDTH> frame_h;
    ap_uint<LIRS_REG_ALPHA_WIDTH> alpha;
    ap_uint<LIRS_REG_ITER_LIMIT_WIDTH> iter_limit;
    ap_uint<LIRS_REG_EQ_THR_WIDTH> eq_thr;
    ap_uint<LIRS_REG_CS_THR_WIDTH> cs_thr;
    ap_uint<LIRS_REG_ISO_THR_WIDTH> iso_thr;
    ap_uint<LIRS_REG_MIN_AREA_WIDTH> min_area;
    ap_uint<LIRS_REG_REF_ANGLE_WIDTH> ref_angle;
    ap_uint<LIRS_REG_MIN_BLOB_WIDTH> min_blob;
#if LIRS_REMC
    RemcRegs remc;
#endif
};

struct Moments {
    ap_uint<MW00> m00;
    ap_uint<MW10> m10;
    ap_uint<MW01> m01;
    ap_uint<MW20> m20;
    ap_uint<MW11> m11;
    ap_uint<MW02> m02;
    ap_uint<MW30> m30;
    ap_uint<MW21> m21;
    ap_uint<MW12> m12;
    ap_uint<MW03> m03;
};

// A closed frame: everything the post-frame stage needs besides the line table.
struct Frame {
    Regs regs;
    ap_uint<16> id;
    ap_uint<16> flags;  // stream flags (no_sof, bad_line, oversize, truncated, runs_full), record bits
    w_t width;
    h_t height;
    run_idx_t n_runs;
    y_t y_f;            // runs_full: the line of the first run not stored
};

// Line-table events of one frame at one beat, in this order: a run ended (stored if the table has room),
// the line ended (rowend), the frame closed.
struct TablePart {
    bool run;
    x_t xa, xb;
    bool eol;
    bool close;
};

enum TokenKind { TOKEN_BEAT = 0, TOKEN_RESET = 1, TOKEN_END = 2 };

// A SOF beat can close one frame (prev: its cut line and its close) and carry events of the frame it
// opens (cur: a one-pixel first line, which may also close it): one token per beat keeps II = 1.
struct Token {
    ap_uint<2> kind;
    TablePart prev, cur;
};

// Tokens of one frame: at most one per stored run plus one per line plus its close.
constexpr int TOKEN_DEPTH = MAX_RUNS + MAX_H + 2;

void stream_stage(hls::stream<video_beat>& video, hls::stream<Token>& tokens, hls::stream<Frame>& closed_sof,
                  hls::stream<Frame>& closed_eol, ap_uint<LIRS_REG_CTRL_WIDTH> ctrl,
                  ap_uint<LIRS_REG_THRESHOLD_WIDTH> threshold, ap_uint<LIRS_REG_FRAME_H_WIDTH> frame_h,
                  ap_uint<LIRS_REG_ALPHA_WIDTH> alpha, ap_uint<LIRS_REG_ITER_LIMIT_WIDTH> iter_limit,
                  ap_uint<LIRS_REG_EQ_THR_WIDTH> eq_thr, ap_uint<LIRS_REG_CS_THR_WIDTH> cs_thr,
                  ap_uint<LIRS_REG_ISO_THR_WIDTH> iso_thr, ap_uint<LIRS_REG_MIN_AREA_WIDTH> min_area,
                  ap_uint<LIRS_REG_REF_ANGLE_WIDTH> ref_angle, ap_uint<LIRS_REG_MIN_BLOB_WIDTH> min_blob,
                  LIRS_REMC_ARGS
                  ap_uint<32> n_beats, ap_uint<1> soft_reset, ap_uint<32>& id, ap_uint<32>& config,
                  ap_uint<32>& capacity, ap_uint<32>& dropped, ap_uint<LIRS_REG_STATUS_WIDTH>& status);

// A stored run; its line follows from the line ends (rowend).
struct Run {
    x_t xa, xb;
};

// part_label (4.0): the kept parts, each a span of the gathered runs
struct PartSpan {
    run_idx_t first, count;
    bool cut;  // table_full: the part reaches the line where the table overflowed
};

struct Parts {
    part_idx_t count;
    ap_uint<16> specks, dropped;
    PartSpan span[MAX_PARTS];
};

void part_label(const Run runs[MAX_RUNS], const run_idx_t rowend[MAX_H], h_t lines, const Frame& f, Parts& parts,
                Run part_runs[MAX_RUNS], y_t part_y[MAX_RUNS]);

// table_walk's DDA a row on (SPEC 4.5): the state {q, r} of K // d, K - q d, and K drops by step.q d + step.r
template <class S, int DW>
void dda_down(S& s, const S& step, ap_uint<DW> d) {
    const ap_int<DW + 1> r = ap_int<DW + 1>(s.r) - step.r;
    if (r < 0) {
        s.r = r + d;
        s.q = s.q - step.q - 1;
    } else {
        s.r = r;
        s.q = s.q - step.q;
    }
}

void post_stage(hls::stream<Token>& tokens, hls::stream<Frame>& closed_sof, hls::stream<Frame>& closed_eol,
                hls::stream<result_word>& result, ap_uint<32> n_beats, ap_uint<32>& frames);

}  // namespace lirs

#endif
