`default_nettype none
// Line-table model for the test benches: rowend[] and run[] memories written through one port by the
// test, read through ports A and B with two cycles of latency like the streaming stage's line_table.
module line_table_model #(
    parameter MAX_W    = 2048,
    parameter MAX_H    = 2048,
    parameter MAX_RUNS = 4096
) (
    input  wire                          clk,
    input  wire                          we_row,
    input  wire [$clog2(MAX_H)-1:0]      wa_row,
    input  wire [$clog2(MAX_RUNS+1)-1:0] wd_row,
    input  wire                          we_run,
    input  wire [$clog2(MAX_RUNS+1)-1:0] wa_run,
    input  wire [2*$clog2(MAX_W)-1:0]    wd_run,
    input  wire [$clog2(MAX_H)-1:0]      rd_row_a,
    output reg  [$clog2(MAX_RUNS+1)-1:0] rowend_a,
    input  wire [$clog2(MAX_RUNS+1)-1:0] rd_run_a,
    output reg  [2*$clog2(MAX_W)-1:0]    run_a,
    input  wire [$clog2(MAX_H)-1:0]      rd_row_b,
    output reg  [$clog2(MAX_RUNS+1)-1:0] rowend_b,
    input  wire [$clog2(MAX_RUNS+1)-1:0] rd_run_b,
    output reg  [2*$clog2(MAX_W)-1:0]    run_b
);
    reg [$clog2(MAX_RUNS+1)-1:0] rowend [0:(1 << $clog2(MAX_H))-1];
    reg [2*$clog2(MAX_W)-1:0]    run    [0:(1 << $clog2(MAX_RUNS+1))-1];
    reg [$clog2(MAX_RUNS+1)-1:0] rowend_a1, rowend_b1;
    reg [2*$clog2(MAX_W)-1:0]    run_a1, run_b1;
    always @(posedge clk) begin
        if (we_row) rowend[wa_row] <= wd_row;
        if (we_run) run[wa_run] <= wd_run;
        rowend_a1 <= rowend[rd_row_a];
        rowend_b1 <= rowend[rd_row_b];
        run_a1    <= run[rd_run_a];
        run_b1    <= run[rd_run_b];
        rowend_a  <= rowend_a1;
        rowend_b  <= rowend_b1;
        run_a     <= run_a1;
        run_b     <= run_b1;
    end
endmodule
`default_nettype wire
