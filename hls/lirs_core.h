// SPDX-License-Identifier: Apache-2.0
// Top-level interface of the LIRS streaming core (hls/README.md, "Top-level interface").
#ifndef LIRS_CORE_H
#define LIRS_CORE_H

#include <ap_int.h>
#include <hls_stream.h>

#include "lirs_layout.h"
#include "lirs_params.h"

#if __has_include(<ap_axi_sdata.h>)
#include <ap_axi_sdata.h>
typedef ap_axiu<8, 1, 1, 1> video_beat;    // tdata pixel, tuser start of frame, tlast end of line
typedef ap_axiu<32, 0, 0, 0> result_word;  // tlast on the last word of a record
#else
// The ap_types copy bundled with hls4ml has no ap_axi_sdata.h: the same members, for C simulation.
struct video_beat {
    ap_uint<8> data;
    ap_uint<1> keep, strb, user, last, id, dest;
};
struct result_word {
    ap_uint<32> data;
    ap_uint<4> keep, strb;
    ap_uint<1> last;
};
#endif

// The REMC registers as arguments, in every declaration of the register list: REMC builds only
#if LIRS_REMC
#define LIRS_REMC_ARGS                                                                                     \
    ap_uint<LIRS_REG_REMC_A11_WIDTH> remc_a11, ap_uint<LIRS_REG_REMC_A12_WIDTH> remc_a12,                 \
        ap_uint<LIRS_REG_REMC_A13_WIDTH> remc_a13, ap_uint<LIRS_REG_REMC_A21_WIDTH> remc_a21,             \
        ap_uint<LIRS_REG_REMC_A22_WIDTH> remc_a22, ap_uint<LIRS_REG_REMC_A23_WIDTH> remc_a23,             \
        ap_uint<LIRS_REG_REMC_A31_WIDTH> remc_a31, ap_uint<LIRS_REG_REMC_A32_WIDTH> remc_a32,
#else
#define LIRS_REMC_ARGS
#endif

// One invocation consumes n_beats beats; frame state carries over between invocations, so the host
// splits the stream wherever it writes a register. soft_reset = 1 first abandons the open frame and
// clears every counter and pending flag, as a reset does. The REMC registers exist in REMC builds only.
void lirs_core(hls::stream<video_beat>& video, hls::stream<result_word>& result,
               ap_uint<LIRS_REG_CTRL_WIDTH> ctrl, ap_uint<LIRS_REG_THRESHOLD_WIDTH> threshold,
               ap_uint<LIRS_REG_FRAME_H_WIDTH> frame_h, ap_uint<LIRS_REG_ALPHA_WIDTH> alpha,
               ap_uint<LIRS_REG_ITER_LIMIT_WIDTH> iter_limit, ap_uint<LIRS_REG_EQ_THR_WIDTH> eq_thr,
               ap_uint<LIRS_REG_CS_THR_WIDTH> cs_thr, ap_uint<LIRS_REG_ISO_THR_WIDTH> iso_thr,
               ap_uint<LIRS_REG_MIN_AREA_WIDTH> min_area, ap_uint<LIRS_REG_REF_ANGLE_WIDTH> ref_angle,
               ap_uint<LIRS_REG_MIN_BLOB_WIDTH> min_blob,
               LIRS_REMC_ARGS
               ap_uint<32> n_beats, ap_uint<1> soft_reset,
               ap_uint<32>& id, ap_uint<32>& config, ap_uint<32>& capacity, ap_uint<32>& frames,
               ap_uint<32>& dropped, ap_uint<LIRS_REG_STATUS_WIDTH>& status);

#endif
