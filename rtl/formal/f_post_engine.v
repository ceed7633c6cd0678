`default_nettype none
`include "lirs_layout.vh"
// Port properties of post_engine (rtl/formal/post_engine.sby) at small parameters.
//
// Environment: a descriptor is held stable until taken (the guarantee of lirs_stream, checked in
// f_lirs_stream.v); resets of any length; line-table data and the record's tready are free.
//
// Checked: the guarantees lirs_stream assumes (a descriptor is taken only while no bank is held,
// rd_release only while one is held, so once per descriptor); the record stream is 34-word records
// with tlast on the last word only, held stable under backpressure; records out <= descriptors
// taken <= records out + 3 (one in the engine, two in result_pack's buffer).
module f_post_engine #(
    parameter MAX_W    = 16,
    parameter MAX_H    = 16,
    parameter MAX_RUNS = 2,
    parameter N_LINES  = 1
) (
    input wire                                  clk,
    input wire                                  rst,
    input wire                                  desc_valid,
    input wire [15:0]                           desc_frame_id,
    input wire [15:0]                           desc_flags,
    input wire [15:0]                           desc_width,
    input wire [15:0]                           desc_height,
    input wire [$clog2(MAX_RUNS+1)-1:0]         desc_n_runs,
    input wire [$clog2(MAX_W)+$clog2(MAX_H):0]     desc_m00,
    input wire [$clog2(MAX_W)*2+$clog2(MAX_H):0]   desc_m10,
    input wire [$clog2(MAX_W)+$clog2(MAX_H)*2:0]   desc_m01,
    input wire [$clog2(MAX_W)*3+$clog2(MAX_H):0]   desc_m20,
    input wire [$clog2(MAX_W)*2+$clog2(MAX_H)*2:0] desc_m11,
    input wire [$clog2(MAX_W)+$clog2(MAX_H)*3:0]   desc_m02,
    input wire [$clog2(MAX_W)*4+$clog2(MAX_H):0]   desc_m30,
    input wire [$clog2(MAX_W)*3+$clog2(MAX_H)*2:0] desc_m21,
    input wire [$clog2(MAX_W)*2+$clog2(MAX_H)*3:0] desc_m12,
    input wire [$clog2(MAX_W)+$clog2(MAX_H)*4:0]   desc_m03,
    input wire [$clog2(MAX_W)-1:0]              desc_xmin,
    input wire [$clog2(MAX_W)-1:0]              desc_xmax,
    input wire [$clog2(MAX_H)-1:0]              desc_ymin,
    input wire [$clog2(MAX_H)-1:0]              desc_ymax,
    input wire [23:0]                           desc_alpha,
    input wire [7:0]                            desc_iter_limit,
    input wire [16:0]                           desc_eq_thr,
    input wire [16:0]                           desc_cs_thr,
    input wire [16:0]                           desc_iso_thr,
    input wire [31:0]                           desc_min_area,
    input wire [23:0]                           desc_ref_angle,
    input wire [$clog2(MAX_RUNS+1)-1:0]         rowend_a,
    input wire [2*$clog2(MAX_W)-1:0]            run_a,
    input wire [$clog2(MAX_RUNS+1)-1:0]         rowend_b,
    input wire [2*$clog2(MAX_W)-1:0]            run_b,
    input wire                                  tready
);
    localparam XW = $clog2(MAX_W);
    localparam YW = $clog2(MAX_H);
    localparam RW = $clog2(MAX_RUNS + 1);
    localparam [5:0] LAST = `LIRS_RECORD_WORDS - 1;

    wire            desc_ready, rd_release, tvalid, tlast, busy;
    wire [31:0]     tdata;
    wire [YW-1:0]   rd_row_a, rd_row_b;
    wire [RW-1:0]   rd_run_a, rd_run_b;

    post_engine #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS), .N_LINES(N_LINES)) dut (
        .clk(clk), .rst(rst),
        .desc_valid(desc_valid), .desc_ready(desc_ready),
        .desc_frame_id(desc_frame_id), .desc_flags(desc_flags), .desc_width(desc_width),
        .desc_height(desc_height), .desc_n_runs(desc_n_runs),
        .desc_m00(desc_m00), .desc_m10(desc_m10), .desc_m01(desc_m01), .desc_m20(desc_m20),
        .desc_m11(desc_m11), .desc_m02(desc_m02), .desc_m30(desc_m30), .desc_m21(desc_m21),
        .desc_m12(desc_m12), .desc_m03(desc_m03),
        .desc_xmin(desc_xmin), .desc_xmax(desc_xmax), .desc_ymin(desc_ymin), .desc_ymax(desc_ymax),
        .desc_alpha(desc_alpha), .desc_iter_limit(desc_iter_limit), .desc_eq_thr(desc_eq_thr),
        .desc_cs_thr(desc_cs_thr), .desc_iso_thr(desc_iso_thr), .desc_min_area(desc_min_area),
        .desc_ref_angle(desc_ref_angle),
        .rd_row_a(rd_row_a), .rowend_a(rowend_a), .rd_run_a(rd_run_a), .run_a(run_a),
        .rd_row_b(rd_row_b), .rowend_b(rowend_b), .rd_run_b(rd_run_b), .run_b(run_b),
        .rd_release(rd_release),
        .m_axis_rec_tdata(tdata), .m_axis_rec_tvalid(tvalid), .m_axis_rec_tready(tready),
        .m_axis_rec_tlast(tlast), .busy(busy));


    reg f_past = 1'b0;
    always @(posedge clk) f_past <= 1'b1;
    always @(*) if (!f_past) assume(rst);
    always @(posedge clk) if (f_past && !$past(rst) && $past(desc_valid && !desc_ready))
        assume(desc_valid && $stable({desc_frame_id, desc_flags, desc_width, desc_height, desc_n_runs, desc_m00, desc_m10,
                                     desc_m01, desc_m20, desc_m11, desc_m02, desc_m30, desc_m21, desc_m12, desc_m03,
                                     desc_xmin, desc_xmax, desc_ymin, desc_ymax, desc_alpha, desc_iter_limit,
                                     desc_eq_thr, desc_cs_thr, desc_iso_thr, desc_min_area, desc_ref_angle}));

    wire       d_take = desc_valid && desc_ready;
    wire       w_out  = tvalid && tready;
    reg        f_held;                        // a descriptor is taken and its bank not released
    reg [3:0]  f_acc, f_recs;                 // descriptors taken, records out (mod 16)
    reg [5:0]  f_word;                        // index of the next word out
    always @(posedge clk)
        if (rst) begin
            f_held <= 1'b0;
            f_acc  <= 4'd0;
            f_recs <= 4'd0;
            f_word <= 6'd0;
        end else begin
            if (d_take) f_held <= 1'b1;
            else if (rd_release) f_held <= 1'b0;
            f_acc  <= f_acc + {3'd0, d_take};
            f_recs <= f_recs + {3'd0, w_out && tlast};
            if (w_out) f_word <= tlast ? 6'd0 : f_word + 6'd1;
        end
    wire [3:0] f_open = f_acc - f_recs;       // descriptors without a complete record
    always @(*) if (f_past && !rst) begin
        assert(!(desc_ready && f_held));
        assert(!(rd_release && !f_held));
        assert(f_open <= 4'd3);
        assert(f_word <= LAST);
        if (tvalid) assert(tlast == (f_word == LAST));
        assert(!(tvalid && f_open == 4'd0));                     // no record without a descriptor
    end
    always @(posedge clk) if (f_past && !$past(rst) && !rst && $past(tvalid && !tready))
        assert(tvalid && $stable({tdata, tlast}));

    always @(*) if (f_past && !rst) begin
        cover(rd_release);
        cover(w_out && tlast);
    end
endmodule
`default_nettype wire
