// SPDX-License-Identifier: Apache-2.0
`default_nettype none
`include "lirs_layout.vh"
// Port properties of post_frame (rtl/formal/post_frame.sby) with a free engine (f_post_seq_free.v:
// any program whose events come in the order of post_frame.lst's main), table_walk and part_label cut
// (their outputs are free).
//
// Environment: a descriptor is held stable until taken (the guarantee of lirs_stream, checked in
// f_lirs_stream.v); resets of any length; line-table data, the record's tready, the engine's writes
// and a walk's end are free.
//
// Checked: the guarantees lirs_stream assumes (desc_ready only with desc_valid and only while no bank
// is held, so it takes one descriptor; rd_release only while one is held); the record stream is
// whole records (LIRS_RECORD_WORDS words, tlast on the last word only), held stable under
// backpressure; no record word before a descriptor is taken. Covered: a frame's second record leaves.
module f_post_frame #(
    parameter MAX_W     = 16,
    parameter MAX_H     = 16,
    parameter MAX_RUNS  = 2,
    parameter N_LINES   = 1,
    parameter MAX_PARTS = 2,
    parameter REMC      = 0
) (
    input wire                          clk,
    input wire                          rst,
    input wire                          desc_valid,
    input wire [15:0]                   desc_frame_id,
    input wire [15:0]                   desc_flags,
    input wire [$clog2(MAX_RUNS+1)-1:0] desc_n_runs,
    input wire [$clog2(MAX_H)-1:0]      desc_y_f,
    input wire [15:0]                   cfg_data,
    input wire [$clog2(MAX_H)+2*$clog2(MAX_W)-1:0] rd_data,
    input wire                          tready
);
`include "lirs_widths.vh"
    localparam [5:0] LAST = `LIRS_RECORD_WORDS - 1;

    wire          desc_ready, rd_release, tvalid, tlast, busy;
    wire [31:0]   tdata;
    wire [RW-1:0] rd_addr;

    // the frame's size does not steer post_frame's control: constants; the page (MIN_BLOB) is free
    post_frame #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS), .N_LINES(N_LINES), .MAX_PARTS(MAX_PARTS),
                 .REMC(REMC)) dut (
        .clk(clk), .rst(rst), .desc_valid(desc_valid), .desc_ready(desc_ready), .desc_frame_id(desc_frame_id),
        .desc_flags(desc_flags), .desc_width(16'd0), .desc_height(16'd0), .desc_n_runs(desc_n_runs),
        .desc_y_f(desc_y_f), .cfg_addr(), .cfg_data(cfg_data),
        .rd_addr(rd_addr), .rd_data(rd_data), .rd_release(rd_release),
        .m_axis_rec_tdata(tdata), .m_axis_rec_tvalid(tvalid), .m_axis_rec_tready(tready),
        .m_axis_rec_tlast(tlast), .busy(busy));

    reg f_past = 1'b0;
    always @(posedge clk) f_past <= 1'b1;
    always @(*) if (!f_past) assume(rst);
    always @(posedge clk) if (f_past && !$past(rst) && $past(desc_valid && !desc_ready))
        assume(desc_valid && $stable({desc_frame_id, desc_flags, desc_n_runs, desc_y_f}));

    wire       d_take = desc_valid && desc_ready;
    wire       w_out  = tvalid && tready;
    reg        f_held;                        // a descriptor is taken and its bank not released
    reg        f_taken;                       // a descriptor is taken since reset
    reg [1:0]  f_recs;                        // records out since the last take (saturating)
    reg [5:0]  f_word;                        // index of the next word out
    always @(posedge clk)
        if (rst) begin
            f_held  <= 1'b0;
            f_taken <= 1'b0;
            f_recs  <= 2'd0;
            f_word  <= 6'd0;
        end else begin
            if (d_take) f_held <= 1'b1;
            else if (rd_release) f_held <= 1'b0;
            if (d_take) f_taken <= 1'b1;
            if (d_take) f_recs <= 2'd0;
            else if (w_out && tlast && f_recs != 2'd3) f_recs <= f_recs + 2'd1;
            if (w_out) f_word <= tlast ? 6'd0 : f_word + 6'd1;
        end
    always @(*) if (f_past && !rst) begin
        assert(!desc_ready || desc_valid);
        assert(!(desc_ready && f_held));
        assert(!(rd_release && !f_held));
        assert(f_word <= LAST);
        if (tvalid) assert(tlast == (f_word == LAST));
        assert(!(tvalid && !f_taken));                           // no record without a descriptor
    end
    always @(posedge clk) if (f_past && !$past(rst) && !rst && $past(tvalid && !tready))
        assert(tvalid && $stable({tdata, tlast}));

    always @(*) if (f_past && !rst) begin
        cover(rd_release);
        cover(w_out && f_recs == 2'd1);                          // a frame's second record leaves
    end
    wire unused = &{1'b0, busy, rd_addr};
endmodule
`default_nettype wire
