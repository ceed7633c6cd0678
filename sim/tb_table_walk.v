// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// table_walk on a line table, its runs' roots (part_label's lookup) and a register file (two read
// copies, as post_seq's) that the test fills through the simulator; the walk's own ports are the test's.
module tb_table_walk #(
    parameter MAX_W    = 2048,
    parameter MAX_H    = 2048,
    parameter MAX_RUNS = 4096
) (
    input  wire                                 clk,
    input  wire                                 rst,
    input  wire                                 start,
    input  wire                                 with_overlap,
    input  wire                                 moments,
    input  wire [$clog2(MAX_RUNS+1)-1:0]        n_runs,
    input  wire [$clog2(MAX_RUNS)-1:0]          part_root,
    output wire                                 done
);
    localparam RW = $clog2(MAX_RUNS + 1);
    localparam AW = $clog2(MAX_RUNS);
    localparam TW = $clog2(MAX_H) + 2 * $clog2(MAX_W);
    wire [RW-1:0] rd_addr;
    wire [TW-1:0] rd_data;
    wire [AW-1:0] rd_root;
    wire [9:0]    ra, rb, wa;
    wire [15:0]   da, db, wd;
    wire          we;
    sdp_ram #(.DEPTH(1 << RW), .DW(TW)) table_ram (
        .clk(clk), .we(1'b0), .waddr({RW{1'b0}}), .wdata({TW{1'b0}}), .raddr(rd_addr), .rdata(rd_data));
    sdp_ram #(.DEPTH(1 << RW), .DW(AW)) root_ram (
        .clk(clk), .we(1'b0), .waddr({RW{1'b0}}), .wdata({AW{1'b0}}), .raddr(rd_addr), .rdata(rd_root));
    sdp_ram #(.DEPTH(1024), .DW(16)) regs_a (.clk(clk), .we(we), .waddr(wa), .wdata(wd), .raddr(ra), .rdata(da));
    sdp_ram #(.DEPTH(1024), .DW(16)) regs_b (.clk(clk), .we(we), .waddr(wa), .wdata(wd), .raddr(rb), .rdata(db));
    table_walk #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS)) dut (
        .clk(clk), .rst(rst), .start(start), .with_overlap(with_overlap), .moments(moments), .run(1'b0), .n_runs(n_runs),
        .part_root(part_root), .rd_addr(rd_addr), .rd_data(rd_data), .rd_root(rd_root), .done(done), .rf_ra(ra), .rf_rb(rb), .rf_da(da), .rf_db(db), .rf_we(we), .rf_wa(wa),
        .rf_wd(wd));
endmodule
`default_nettype wire
