// SPDX-License-Identifier: Apache-2.0
`default_nettype none
`include "lirs_layout.vh"
// Port properties of lirs_stream (rtl/formal/lirs_stream.sby) at small parameters.
//
// Environment: the video master keeps a beat stable until it is taken; the post-frame side raises
// desc_ready only while a descriptor is offered and it holds no bank, and pulses rd_release only while
// it holds a bank (the guarantees of post_frame). Everything else (configuration, read addresses, reset
// at any time after the first cycle) is free.
//
// Checked: tready is low only during reset and for a SOF beat while both banks are taken; descriptor
// k is frame k (frame id), is held stable until taken and carries the registers latched at frame k's
// SOF; there are never more descriptors than started frames, and a closed frame's descriptor is
// valid at most SETTLE cycles after the last beat; every beat taken outside a frame counts in DROPPED
// once, and a frame without geometry faults has exactly W_f x H_f beats.
module f_lirs_stream #(
    parameter MAX_W    = 16,
    parameter MAX_H    = 16,
    parameter MAX_RUNS = 2,
    parameter SETTLE   = 4
) (
    input wire                          clk,
    input wire                          rst,
    input wire [7:0]                    tdata,
    input wire                          tvalid,
    input wire                          tuser,
    input wire                          tlast,
    input wire [0:0]                    cfg_ctrl,
    input wire [7:0]                    cfg_threshold,
    input wire [15:0]                   cfg_frame_h,
    input wire                          desc_ready,
    input wire [$clog2(MAX_RUNS+1)-1:0] rd_addr,
    input wire                          rd_release
);
    localparam XW = $clog2(MAX_W);
    localparam YW = $clog2(MAX_H);
    localparam RW = $clog2(MAX_RUNS + 1);
    localparam DW = 16 * 4 + RW + 1 + YW;

    wire                 tready, desc_valid, desc_bank, in_frame;
    wire [15:0]          desc_frame_id, desc_flags, desc_width, desc_height;
    wire [RW-1:0]        desc_n_runs;
    wire [YW-1:0]        desc_y_f;
    wire [31:0]          dropped;
    wire                 sof_o, sof_bank;
    reg  [1:0]           f_pbusy;            // lirs_regs' page copy, one cycle here
    wire [YW+2*XW-1:0]   rd_data;

    lirs_stream #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS)) dut (
        .clk(clk), .rst(rst),
        .s_axis_video_tdata(tdata), .s_axis_video_tvalid(tvalid), .s_axis_video_tready(tready),
        .s_axis_video_tuser(tuser), .s_axis_video_tlast(tlast),
        .cfg_ctrl(cfg_ctrl), .cfg_threshold(cfg_threshold), .cfg_frame_h(cfg_frame_h), .sof(sof_o),
        .sof_bank(sof_bank), .page_busy(f_pbusy), .desc_valid(desc_valid), .desc_ready(desc_ready),
        .desc_bank(desc_bank),
        .desc_frame_id(desc_frame_id), .desc_flags(desc_flags), .desc_width(desc_width),
        .desc_height(desc_height), .desc_n_runs(desc_n_runs), .desc_y_f(desc_y_f),
        .rd_addr(rd_addr), .rd_data(rd_data),
        .rd_release(rd_release), .in_frame(in_frame), .dropped(dropped));

    wire [DW-1:0] desc = {desc_bank, desc_frame_id, desc_flags, desc_width, desc_height, desc_n_runs,
                          desc_y_f};

    reg f_past = 1'b0;
    always @(posedge clk) f_past <= 1'b1;
    always @(*) if (!f_past) assume(rst);

    wire beat   = tvalid && tready;
    wire sof    = beat && tuser;
    wire d_take = desc_valid && desc_ready;

    // frames started, descriptors taken, banks released; the post-frame side holds a bank
    reg [15:0] f_sof, f_desc, f_rel;
    reg        f_held;
    always @(posedge clk)
        if (rst) begin
            f_sof  <= 16'd0;
            f_desc <= 16'd0;
            f_rel  <= 16'd0;
            f_held <= 1'b0;
        end else begin
            f_sof  <= f_sof + {15'd0, sof};
            f_desc <= f_desc + {15'd0, d_take};
            f_rel  <= f_rel + {15'd0, rd_release};
            if (d_take) f_held <= 1'b1;
            else if (rd_release) f_held <= 1'b0;
        end
    wire [15:0] f_banks   = f_sof - f_rel;         // banks taken by frames
    wire [15:0] f_pending = f_sof - f_desc;        // started frames without a descriptor taken

    // environment
    always @(posedge clk) if (f_past && !$past(rst) && $past(tvalid && !tready))
        assume(tvalid && $stable({tdata, tuser, tlast}));
    always @(*) begin
        assume(!(desc_ready && (f_held || !desc_valid)));
        assume(!(rd_release && !f_held));
    end

    // the beat taken one cycle ago, as seen by the framing in this cycle: taken outside a frame
    // (dropped) when it is no SOF and no frame is open now
    reg       f_b, f_bsof;
    always @(posedge clk) begin
        f_b     <= beat && !rst;
        f_bsof  <= tuser;
    end
    wire f_in = f_b && (f_bsof || in_frame);   // a pixel of frame f_sof - 1

    // per bank (frame parity): beats of its frame
    reg [31:0]   f_drop;
    reg [9:0]    f_cnt  [0:1];
    wire         f_cur = f_sof[0] ^ 1'b1;
    always @(posedge clk) begin
        if (rst) f_drop <= 32'd0;
        else if (f_b && !f_in) f_drop <= f_drop + 32'd1;
        if (f_in) f_cnt[f_cur] <= (f_bsof ? 10'd0 : f_cnt[f_cur]) + 10'd1;
        f_pbusy <= rst ? 2'b00 : {sof_o & sof_bank, sof_o & ~sof_bank};
    end

    // cycles since the last beat taken, saturating
    reg [3:0] f_quiet;
    always @(posedge clk)
        if (rst || beat) f_quiet <= 4'd0;
        else if (f_quiet != 4'd15) f_quiet <= f_quiet + 4'd1;

    localparam [15:0] GEOM = (16'd1 << `LIRS_FLAG_BAD_LINE) | (16'd1 << `LIRS_FLAG_OVERSIZE)
                           | (16'd1 << `LIRS_FLAG_TRUNCATED);
    wire [9:0] f_area = desc_width[9:0] * desc_height[9:0];
    always @(*) if (f_past) begin
        if (rst) assert(!tready);
        else begin
            // tready: low only for a SOF beat while both banks are taken
            assert(f_banks <= 16'd2);
            assert(tready == (!tuser || f_banks != 16'd2));
            assert(sof_o == sof && (!sof || sof_bank == f_sof[0]));
            // descriptor k is frame k; never one without a started frame
            assert(f_pending <= 16'd2);
            if (desc_valid) begin
                assert(f_pending != 16'd0);
                assert(desc_frame_id == f_desc);
                assert(!f_pbusy[desc_bank]);              // its register page is latched
                if ((desc_flags & GEOM) == 16'd0) begin
                    assert(desc_width <= MAX_W && desc_height <= MAX_H);
                    assert(f_area == f_cnt[f_desc[0]]);
                end
            end
            // a closed frame's descriptor is not lost
            if (f_quiet >= SETTLE && !in_frame && f_pending != 16'd0) assert(desc_valid);
            assert(dropped == f_drop);
        end
    end
    always @(posedge clk) if (f_past && !$past(rst) && !rst && $past(desc_valid && !desc_ready))
        assert(desc_valid && $stable(desc));

    // reachability: each stream fault in a descriptor, a stalled SOF, back-to-back 1x1 frames,
    // a descriptor after a reset in the middle of a frame
    reg f_b2b, f_rst_mid;
    always @(posedge clk)
        if (!f_past) begin
            f_b2b     <= 1'b0;
            f_rst_mid <= 1'b0;
        end else begin
            if (sof && f_b && f_bsof) f_b2b <= 1'b1;
            if (rst && in_frame) f_rst_mid <= 1'b1;
        end
    always @(*) if (f_past && !rst) begin
        cover(desc_valid && desc_flags[`LIRS_FLAG_BAD_LINE]);
        cover(desc_valid && desc_flags[`LIRS_FLAG_NO_SOF]);
        cover(desc_valid && desc_flags[`LIRS_FLAG_OVERSIZE]);
        cover(desc_valid && desc_flags[`LIRS_FLAG_TRUNCATED]);
        cover(desc_valid && desc_flags[`LIRS_FLAG_RUNS_FULL]);
        cover(desc_valid && desc_flags == 16'd0 && desc_n_runs == 0 && desc_width == 2 && desc_height == 2);
        cover(tvalid && tuser && !tready);
        cover(f_b2b && d_take && f_desc == 16'd1);
        cover(f_rst_mid && d_take);
    end
endmodule
`default_nettype wire
