// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// part_label on a line table that the test fills through the simulator; the unit's own ports are the
// test's.
module tb_part_label #(
    parameter MAX_W     = 2048,
    parameter MAX_H     = 2048,
    parameter MAX_RUNS  = 4096,
    parameter MAX_PARTS = 16
) (
    input  wire                                  clk,
    input  wire                                  rst,
    input  wire                                  start,
    input  wire [$clog2(MAX_RUNS+1)-1:0]         n_runs,
    input  wire [15:0]                           min_blob,
    input  wire                                  runs_full,
    input  wire [$clog2(MAX_H)-1:0]              y_f,
    output wire                                  done,
    output wire [$clog2(MAX_PARTS+1)-1:0]        parts,
    output wire [15:0]                           specks,
    output wire [15:0]                           dropped,
    input  wire [$clog2(MAX_PARTS < 2 ? 2 : MAX_PARTS)-1:0] kp_addr,
    output wire [$clog2(MAX_RUNS)-1:0]           kp_root,
    output wire                                  kp_cut,
    input  wire [$clog2(MAX_RUNS)-1:0]           rt_addr,
    output wire [$clog2(MAX_RUNS)-1:0]           rt_root
);
    localparam RW = $clog2(MAX_RUNS + 1);
    localparam AW = $clog2(MAX_RUNS);
    localparam TW = $clog2(MAX_H) + 2 * $clog2(MAX_W);
    wire [RW-1:0] tb_addr;
    wire [TW-1:0] tb_data;
    sdp_ram #(.DEPTH(MAX_RUNS), .DW(TW)) table_ram (
        .clk(clk), .we(1'b0), .waddr({AW{1'b0}}), .wdata({TW{1'b0}}), .raddr(tb_addr[AW-1:0]), .rdata(tb_data));
    part_label #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS), .MAX_PARTS(MAX_PARTS)) dut (
        .clk(clk), .rst(rst), .start(start), .n_runs(n_runs), .min_blob(min_blob), .runs_full(runs_full),
        .y_f(y_f), .done(done), .tb_addr(tb_addr), .tb_data(tb_data), .parts(parts), .specks(specks),
        .dropped(dropped), .kp_addr(kp_addr), .kp_root(kp_root), .kp_cut(kp_cut), .rt_addr(rt_addr),
        .rt_root(rt_root));
    generate
        if (RW > AW) begin : idx_msb
            wire unused = &{1'b0, tb_addr[RW-1]};                    // run indices are < MAX_RUNS
        end
    endgenerate
endmodule
`default_nettype wire
