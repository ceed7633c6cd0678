// SPDX-License-Identifier: Apache-2.0
// Top level: the streaming stage and the post-frame stage run concurrently (DATAFLOW). The token FIFO
// holds one frame's line table while the post-frame stage works on the previous frame's: the two banks
// of SPEC 3.3.
#include "lirs_stages.h"

using namespace lirs;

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
               ap_uint<32>& dropped, ap_uint<LIRS_REG_STATUS_WIDTH>& status) {
#pragma HLS INTERFACE mode = axis port = video register_mode = both
#pragma HLS INTERFACE mode = axis port = result register_mode = both
#pragma HLS INTERFACE mode = s_axilite port = ctrl bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = threshold bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = frame_h bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = alpha bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = iter_limit bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = eq_thr bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = cs_thr bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = iso_thr bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = min_area bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = ref_angle bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = min_blob bundle = regs
#if LIRS_REMC
#pragma HLS INTERFACE mode = s_axilite port = remc_a11 bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = remc_a12 bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = remc_a13 bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = remc_a21 bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = remc_a22 bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = remc_a23 bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = remc_a31 bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = remc_a32 bundle = regs
#endif
#pragma HLS INTERFACE mode = s_axilite port = n_beats bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = soft_reset bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = id bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = config bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = capacity bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = frames bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = dropped bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = status bundle = regs
#pragma HLS INTERFACE mode = s_axilite port = return bundle = regs
#pragma HLS DATAFLOW
    hls::stream<Token> tokens("tokens");
    hls::stream<Frame> closed_sof("closed_sof"), closed_eol("closed_eol");
#pragma HLS STREAM variable = tokens depth = TOKEN_DEPTH
#pragma HLS BIND_STORAGE variable = tokens type = fifo impl = bram
#pragma HLS STREAM variable = closed_sof depth = 2
#pragma HLS STREAM variable = closed_eol depth = 2
    stream_stage(video, tokens, closed_sof, closed_eol, ctrl, threshold, frame_h, alpha, iter_limit, eq_thr,
                 cs_thr, iso_thr, min_area, ref_angle, min_blob,
#if LIRS_REMC
                 remc_a11, remc_a12, remc_a13, remc_a21, remc_a22, remc_a23, remc_a31, remc_a32,
#endif
                 n_beats, soft_reset, id, config, capacity, dropped, status);
    post_stage(tokens, closed_sof, closed_eol, result, n_beats, frames);
}
