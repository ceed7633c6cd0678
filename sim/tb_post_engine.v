`default_nettype none
// post_engine with a line-table model the test fills through its write port; the descriptor and the
// record stream are the engine's own ports.
module tb_post_engine #(
    parameter MAX_W    = 2048,
    parameter MAX_H    = 2048,
    parameter MAX_RUNS = 4096,
    parameter N_LINES  = 2
) (
    input  wire                          clk,
    input  wire                          rst,
    input  wire                          we_row,
    input  wire [$clog2(MAX_H)-1:0]      wa_row,
    input  wire [$clog2(MAX_RUNS+1)-1:0] wd_row,
    input  wire                          we_run,
    input  wire [$clog2(MAX_RUNS+1)-1:0] wa_run,
    input  wire [2*$clog2(MAX_W)-1:0]    wd_run,
    input  wire                          desc_valid,
    output wire                          desc_ready,
    input  wire [15:0]                   desc_frame_id,
    input  wire [15:0]                   desc_flags,
    input  wire [15:0]                   desc_width,
    input  wire [15:0]                   desc_height,
    input  wire [$clog2(MAX_RUNS+1)-1:0] desc_n_runs,
    input  wire [$clog2(MAX_W)+$clog2(MAX_H):0]     desc_m00,
    input  wire [$clog2(MAX_W)*2+$clog2(MAX_H):0]   desc_m10,
    input  wire [$clog2(MAX_W)+$clog2(MAX_H)*2:0]   desc_m01,
    input  wire [$clog2(MAX_W)*3+$clog2(MAX_H):0]   desc_m20,
    input  wire [$clog2(MAX_W)*2+$clog2(MAX_H)*2:0] desc_m11,
    input  wire [$clog2(MAX_W)+$clog2(MAX_H)*3:0]   desc_m02,
    input  wire [$clog2(MAX_W)*4+$clog2(MAX_H):0]   desc_m30,
    input  wire [$clog2(MAX_W)*3+$clog2(MAX_H)*2:0] desc_m21,
    input  wire [$clog2(MAX_W)*2+$clog2(MAX_H)*3:0] desc_m12,
    input  wire [$clog2(MAX_W)+$clog2(MAX_H)*4:0]   desc_m03,
    input  wire [$clog2(MAX_W)-1:0]      desc_xmin,
    input  wire [$clog2(MAX_W)-1:0]      desc_xmax,
    input  wire [$clog2(MAX_H)-1:0]      desc_ymin,
    input  wire [$clog2(MAX_H)-1:0]      desc_ymax,
    input  wire [23:0]                   desc_alpha,
    input  wire [7:0]                    desc_iter_limit,
    input  wire [16:0]                   desc_eq_thr,
    input  wire [16:0]                   desc_cs_thr,
    input  wire [16:0]                   desc_iso_thr,
    input  wire [31:0]                   desc_min_area,
    input  wire [23:0]                   desc_ref_angle,
    output wire                          rd_release,
    output wire [31:0]                   m_axis_rec_tdata,
    output wire                          m_axis_rec_tvalid,
    input  wire                          m_axis_rec_tready,
    output wire                          m_axis_rec_tlast,
    output wire                          busy
);
    wire [$clog2(MAX_H)-1:0]      rd_row_a, rd_row_b;
    wire [$clog2(MAX_RUNS+1)-1:0] rowend_a, rowend_b, rd_run_a, rd_run_b;
    wire [2*$clog2(MAX_W)-1:0]    run_a, run_b;
    line_table_model #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS)) u_table (
        .clk(clk), .we_row(we_row), .wa_row(wa_row), .wd_row(wd_row),
        .we_run(we_run), .wa_run(wa_run), .wd_run(wd_run),
        .rd_row_a(rd_row_a), .rowend_a(rowend_a), .rd_run_a(rd_run_a), .run_a(run_a),
        .rd_row_b(rd_row_b), .rowend_b(rowend_b), .rd_run_b(rd_run_b), .run_b(run_b));
    post_engine #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS), .N_LINES(N_LINES)) u_post (
        .clk(clk), .rst(rst), .desc_valid(desc_valid), .desc_ready(desc_ready),
        .desc_frame_id(desc_frame_id), .desc_flags(desc_flags), .desc_width(desc_width),
        .desc_height(desc_height), .desc_n_runs(desc_n_runs), .desc_m00(desc_m00), .desc_m10(desc_m10),
        .desc_m01(desc_m01), .desc_m20(desc_m20), .desc_m11(desc_m11), .desc_m02(desc_m02),
        .desc_m30(desc_m30), .desc_m21(desc_m21), .desc_m12(desc_m12), .desc_m03(desc_m03),
        .desc_xmin(desc_xmin), .desc_xmax(desc_xmax), .desc_ymin(desc_ymin), .desc_ymax(desc_ymax),
        .desc_alpha(desc_alpha), .desc_iter_limit(desc_iter_limit), .desc_eq_thr(desc_eq_thr),
        .desc_cs_thr(desc_cs_thr), .desc_iso_thr(desc_iso_thr), .desc_min_area(desc_min_area),
        .desc_ref_angle(desc_ref_angle),
        .rd_row_a(rd_row_a), .rowend_a(rowend_a), .rd_run_a(rd_run_a), .run_a(run_a),
        .rd_row_b(rd_row_b), .rowend_b(rowend_b), .rd_run_b(rd_run_b), .run_b(run_b),
        .rd_release(rd_release), .m_axis_rec_tdata(m_axis_rec_tdata), .m_axis_rec_tvalid(m_axis_rec_tvalid),
        .m_axis_rec_tready(m_axis_rec_tready), .m_axis_rec_tlast(m_axis_rec_tlast), .busy(busy));
endmodule
`default_nettype wire
