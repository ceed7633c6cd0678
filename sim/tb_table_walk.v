`default_nettype none
// table_walk with a line-table model the test fills through its write port.
module tb_table_walk #(
    parameter MAX_W    = 2048,
    parameter MAX_H    = 2048,
    parameter MAX_RUNS = 4096
) (
    input  wire                          clk,
    input  wire                          rst,
    input  wire                          we_row,
    input  wire [$clog2(MAX_H)-1:0]      wa_row,
    input  wire [$clog2(MAX_RUNS+1)-1:0] wd_row,
    input  wire                          we_run,
    input  wire [$clog2(MAX_RUNS+1)-1:0] wa_run,
    input  wire [2*$clog2(MAX_W)-1:0]    wd_run,
    input  wire                          start,
    input  wire [$clog2(MAX_H)-1:0]      a_row,
    input  wire [$clog2(MAX_H):0]        a_rows,
    input  wire [$clog2(MAX_H)-1:0]      b_row,
    input  wire [$clog2(MAX_H):0]        b_rows,
    input  wire                          self_pair,
    input  wire [$clog2(MAX_W):0]        cx2,
    output wire [1:0]                    f_valid,
    output wire [2*$clog2(MAX_W)-1:0]    f_xa,
    output wire [2*$clog2(MAX_W)-1:0]    f_xb,
    output wire [2*$clog2(MAX_H)-1:0]    f_y,
    output wire [1:0]                    f_step,
    output wire                          done,
    output wire [$clog2(MAX_W)+$clog2(MAX_H):0] overlap
);
    wire [$clog2(MAX_H)-1:0]      rd_row_a, rd_row_b;
    wire [$clog2(MAX_RUNS+1)-1:0] rowend_a, rowend_b, rd_run_a, rd_run_b;
    wire [2*$clog2(MAX_W)-1:0]    run_a, run_b;
    line_table_model #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS)) u_table (
        .clk(clk), .we_row(we_row), .wa_row(wa_row), .wd_row(wd_row),
        .we_run(we_run), .wa_run(wa_run), .wd_run(wd_run),
        .rd_row_a(rd_row_a), .rowend_a(rowend_a), .rd_run_a(rd_run_a), .run_a(run_a),
        .rd_row_b(rd_row_b), .rowend_b(rowend_b), .rd_run_b(rd_run_b), .run_b(run_b));
    table_walk #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS)) u_walk (
        .clk(clk), .rst(rst), .start(start), .a_row(a_row), .a_rows(a_rows), .b_row(b_row),
        .b_rows(b_rows), .self_pair(self_pair), .cx2(cx2),
        .rd_row_a(rd_row_a), .rowend_a(rowend_a), .rd_run_a(rd_run_a), .run_a(run_a),
        .rd_row_b(rd_row_b), .rowend_b(rowend_b), .rd_run_b(rd_run_b), .run_b(run_b),
        .f_valid(f_valid), .f_xa(f_xa), .f_xb(f_xb), .f_y(f_y), .f_step(f_step),
        .done(done), .overlap(overlap));
endmodule
`default_nettype wire
