// SPDX-License-Identifier: Apache-2.0
`default_nettype none
`include "lirs_layout.vh"
// The streaming stage (SPEC 3): frame_ctrl (with binarize) -> line_table. It keeps nothing per part:
// the post-frame stage finds the parts in the line table (SPEC 4.0).
// Hands each closed frame to the post-frame stage as a descriptor (valid/ready, held stable while
// not accepted) and serves the descriptor's bank of the line table on its read port.
module lirs_stream (clk, rst, s_axis_video_tdata, s_axis_video_tvalid, s_axis_video_tready,
                   s_axis_video_tuser, s_axis_video_tlast, cfg_ctrl, cfg_threshold, cfg_frame_h, sof,
                   sof_bank, page_busy, desc_valid, desc_ready, desc_bank, desc_frame_id, desc_flags,
                   desc_width, desc_height, desc_n_runs, desc_y_f, rd_addr, rd_data, rd_release, in_frame,
                   dropped);
    parameter MAX_W    = 2048;
    parameter MAX_H    = 2048;
    parameter MAX_RUNS = 4096;
`include "lirs_widths.vh"

    input  wire               clk;
    input  wire               rst;
    input  wire [7:0]         s_axis_video_tdata;
    input  wire               s_axis_video_tvalid;
    output wire               s_axis_video_tready;
    input  wire               s_axis_video_tuser;
    input  wire               s_axis_video_tlast;
    input  wire [0:0]         cfg_ctrl;
    input  wire [7:0]         cfg_threshold;
    input  wire [15:0]        cfg_frame_h;
    output wire               sof;         // a SOF beat is accepted (lirs_regs latches its page) ...
    output wire               sof_bank;    // ... into this bank
    input  wire [1:0]         page_busy;   // per bank: the page is not yet latched (holds the descriptor)
    output wire               desc_valid;
    input  wire               desc_ready;  // only with desc_valid (post_frame's, rtl/formal/post_frame.sby)
    output wire               desc_bank;
    output wire [15:0]        desc_frame_id;
    output wire [15:0]        desc_flags;
    output wire [15:0]        desc_width;
    output wire [15:0]        desc_height;
    output wire [RW-1:0]      desc_n_runs;
    output wire [YW-1:0]      desc_y_f;    // runs_full: the line of the first run not stored
    input  wire [RW-1:0]      rd_addr;
    output wire [YW+2*XW-1:0] rd_data;
    input  wire               rd_release;
    output wire               in_frame;
    output wire [31:0]        dropped;

    lirs_check_params #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS)) u_check ();

    wire          next_bank, next_free, alloc;
    wire          ev_sof, ev_bank, ev_pix, ev_part, ev_eol, ev_cut;
    wire [XW-1:0] ev_x;
    wire [YW-1:0] ev_y, ev_cut_y;
    wire [1:0]    ev_close;
    wire [15:0]   fc_flags;
    wire          full;

    frame_ctrl #(.MAX_W(MAX_W), .MAX_H(MAX_H)) u_frame_ctrl (
        .clk(clk), .rst(rst),
        .s_axis_video_tdata(s_axis_video_tdata), .s_axis_video_tvalid(s_axis_video_tvalid),
        .s_axis_video_tready(s_axis_video_tready), .s_axis_video_tuser(s_axis_video_tuser),
        .s_axis_video_tlast(s_axis_video_tlast),
        .cfg_ctrl(cfg_ctrl), .cfg_threshold(cfg_threshold), .cfg_frame_h(cfg_frame_h),
        .next_bank(next_bank), .next_free(next_free), .alloc(alloc),
        .ev_sof(ev_sof), .ev_bank(ev_bank), .ev_pix(ev_pix), .ev_part(ev_part), .ev_x(ev_x),
        .ev_y(ev_y), .ev_eol(ev_eol), .ev_cut(ev_cut), .ev_cut_y(ev_cut_y), .ev_close(ev_close),
        .desc_sel(desc_bank), .desc_frame_id(desc_frame_id), .desc_flags(fc_flags),
        .desc_width(desc_width), .desc_height(desc_height), .in_frame(in_frame), .dropped(dropped)
    );

    line_table #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS)) u_line_table (
        .clk(clk), .rst(rst),
        .ev_sof(ev_sof), .ev_bank(ev_bank), .ev_pix(ev_pix), .ev_part(ev_part), .ev_x(ev_x),
        .ev_y(ev_y), .ev_eol(ev_eol), .ev_cut(ev_cut), .ev_cut_y(ev_cut_y),
        .ev_close(ev_close), .alloc(alloc), .next_bank(next_bank), .next_free(next_free),
        .page_busy(page_busy), .desc_valid(desc_valid), .desc_ready(desc_ready), .desc_bank(desc_bank),
        .desc_n_runs(desc_n_runs), .desc_full(full), .desc_y_f(desc_y_f),
        .rd_addr(rd_addr), .rd_data(rd_data), .rd_release(rd_release)
    );

    assign sof        = alloc;
    assign sof_bank   = next_bank;
    assign desc_flags = fc_flags | ({15'd0, full} << `LIRS_FLAG_RUNS_FULL);
endmodule
`default_nettype wire
