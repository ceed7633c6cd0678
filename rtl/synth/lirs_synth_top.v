// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// Place-and-route wrapper of lirs_core for parts with few pins: every core input comes from a shift
// register fed by the pin `din`, and all core outputs are XOR-folded into the registered pin `dout`.
// No input is constant and every output bit reaches a pin, so synthesis keeps the whole core.
module lirs_synth_top #(
    parameter MAX_W     = 2048,
    parameter MAX_H     = 2048,
    parameter MAX_RUNS  = 4096,
    parameter N_LINES   = 2,
    parameter MAX_PARTS = 16,
    parameter REMC      = 0
) (
    input  wire clk,
    input  wire din,
    output reg  dout
);
    localparam NI = 70;  // rst 1 + video 11 + AXI4-Lite 57 + record tready 1
    localparam NO = 76;  // video tready 1 + AXI4-Lite 42 + record 34

    reg  [NI-1:0] sin;
    wire [NO-1:0] o;
    reg  [18:0]   fold;  // one register level of 4-input XORs keeps the fold off the critical path
    integer k;

    always @(posedge clk) begin
        sin <= {sin[NI-2:0], din};
        for (k = 0; k < 19; k = k + 1) fold[k] <= ^o[4*k +: 4];
        dout <= ^fold;
    end

    lirs_core #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS), .N_LINES(N_LINES), .MAX_PARTS(MAX_PARTS),
                .REMC(REMC)) core (
        .clk(clk), .rst(sin[0]),
        .s_axis_video_tdata(sin[8:1]), .s_axis_video_tvalid(sin[9]), .s_axis_video_tready(o[0]),
        .s_axis_video_tuser(sin[10]), .s_axis_video_tlast(sin[11]),
        .s_axil_awaddr(sin[19:12]), .s_axil_awvalid(sin[20]), .s_axil_awready(o[1]),
        .s_axil_wdata(sin[52:21]), .s_axil_wstrb(sin[56:53]), .s_axil_wvalid(sin[57]), .s_axil_wready(o[2]),
        .s_axil_bresp(o[4:3]), .s_axil_bvalid(o[5]), .s_axil_bready(sin[58]),
        .s_axil_araddr(sin[66:59]), .s_axil_arvalid(sin[67]), .s_axil_arready(o[6]),
        .s_axil_rdata(o[38:7]), .s_axil_rresp(o[40:39]), .s_axil_rvalid(o[41]), .s_axil_rready(sin[68]),
        .m_axis_rec_tdata(o[73:42]), .m_axis_rec_tvalid(o[74]), .m_axis_rec_tready(sin[69]),
        .m_axis_rec_tlast(o[75]));
endmodule
`default_nettype wire
