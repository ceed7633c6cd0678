// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// LIRS rotation-angle core (reference/SPEC.md): AXI4-Stream video in, a 36-word record per part out,
// configuration over AXI4-Lite. lirs_regs -> lirs_stream (streaming stage) -> post_frame (post-frame
// stage); the two stages meet at a frame descriptor and the double-buffered line table.
module lirs_core #(
    parameter MAX_W    = 2048,
    parameter MAX_H    = 2048,
    parameter MAX_RUNS = 4096,
    parameter N_LINES  = 2,
    parameter MAX_PARTS = 16,
    parameter REMC     = 0                 // 1: REMC, the perspective correction (SPEC 4.10; CAPACITY bit 8)
) (
    input  wire        clk,
    input  wire        rst,
    input  wire [7:0]  s_axis_video_tdata,
    input  wire        s_axis_video_tvalid,
    output wire        s_axis_video_tready,
    input  wire        s_axis_video_tuser,
    input  wire        s_axis_video_tlast,
    input  wire [7:0]  s_axil_awaddr,
    input  wire        s_axil_awvalid,
    output wire        s_axil_awready,
    input  wire [31:0] s_axil_wdata,
    input  wire [3:0]  s_axil_wstrb,
    input  wire        s_axil_wvalid,
    output wire        s_axil_wready,
    output wire [1:0]  s_axil_bresp,
    output wire        s_axil_bvalid,
    input  wire        s_axil_bready,
    input  wire [7:0]  s_axil_araddr,
    input  wire        s_axil_arvalid,
    output wire        s_axil_arready,
    output wire [31:0] s_axil_rdata,
    output wire [1:0]  s_axil_rresp,
    output wire        s_axil_rvalid,
    input  wire        s_axil_rready,
    output wire [31:0] m_axis_rec_tdata,
    output wire        m_axis_rec_tvalid,
    input  wire        m_axis_rec_tready,
    output wire        m_axis_rec_tlast
);
`include "lirs_widths.vh"

    wire [0:0]  cfg_ctrl;
    wire [7:0]  cfg_threshold;
    wire [15:0] cfg_frame_h, page_data;
    wire [31:0] dropped;
    wire [5:0]  page_addr;
    wire [1:0]  page_busy;
    wire        in_frame, busy, sof, sof_bank, desc_bank;
    reg  [31:0] frames;
    reg         rec_end;

    generate
        if (REMC != 0 && REMC != 1) begin : g_bad_remc
`ifndef __ICARUS__
            $error("%m: REMC = %0d must be 0 or 1", REMC);
`endif
            lirs_invalid_parameter u_stop ();
        end
    endgenerate

    // FRAMES counts a record one cycle after its last word, so that no 32-bit increment sits behind
    // the record handshake (tlast is a block RAM output where result_pack's buffer is one, e.g. iCE40)
    always @(posedge clk)
        if (rst) begin
            rec_end <= 1'b0;
            frames  <= 32'd0;
        end else begin
            rec_end <= m_axis_rec_tvalid && m_axis_rec_tready && m_axis_rec_tlast;
            if (rec_end) frames <= frames + 32'd1;
        end

    lirs_regs #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS), .N_LINES(N_LINES), .MAX_PARTS(MAX_PARTS),
                .REMC(REMC)) regs (
        .clk(clk), .rst(rst),
        .s_axil_awaddr(s_axil_awaddr), .s_axil_awvalid(s_axil_awvalid), .s_axil_awready(s_axil_awready),
        .s_axil_wdata(s_axil_wdata), .s_axil_wstrb(s_axil_wstrb), .s_axil_wvalid(s_axil_wvalid),
        .s_axil_wready(s_axil_wready), .s_axil_bresp(s_axil_bresp), .s_axil_bvalid(s_axil_bvalid),
        .s_axil_bready(s_axil_bready), .s_axil_araddr(s_axil_araddr), .s_axil_arvalid(s_axil_arvalid),
        .s_axil_arready(s_axil_arready), .s_axil_rdata(s_axil_rdata), .s_axil_rresp(s_axil_rresp),
        .s_axil_rvalid(s_axil_rvalid), .s_axil_rready(s_axil_rready),
        .cfg_ctrl(cfg_ctrl), .cfg_threshold(cfg_threshold), .cfg_frame_h(cfg_frame_h),
        .sof(sof), .sof_bank(sof_bank), .page_busy(page_busy), .page_bank(desc_bank), .page_addr(page_addr),
        .page_data(page_data), .frames(frames), .dropped(dropped), .in_frame(in_frame), .busy(busy));

    // frame descriptor and line-table read ports between the two stages
    wire                      desc_valid, desc_ready, rd_release;
    wire [15:0]               desc_frame_id, desc_flags, desc_width, desc_height;
    wire [RW-1:0]             desc_n_runs;
    wire [YW-1:0]             desc_y_f;
    wire [RW-1:0]             rd_addr;
    wire [YW+2*XW-1:0]        rd_data;

    lirs_stream #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS)) stream (
        .clk(clk), .rst(rst),
        .s_axis_video_tdata(s_axis_video_tdata), .s_axis_video_tvalid(s_axis_video_tvalid),
        .s_axis_video_tready(s_axis_video_tready), .s_axis_video_tuser(s_axis_video_tuser),
        .s_axis_video_tlast(s_axis_video_tlast),
        .cfg_ctrl(cfg_ctrl), .cfg_threshold(cfg_threshold), .cfg_frame_h(cfg_frame_h), .sof(sof),
        .sof_bank(sof_bank), .page_busy(page_busy), .desc_valid(desc_valid), .desc_ready(desc_ready),
        .desc_bank(desc_bank),
        .desc_frame_id(desc_frame_id), .desc_flags(desc_flags), .desc_width(desc_width),
        .desc_height(desc_height), .desc_n_runs(desc_n_runs),
        .desc_y_f(desc_y_f),
        .rd_addr(rd_addr), .rd_data(rd_data), .rd_release(rd_release), .in_frame(in_frame), .dropped(dropped));

    // The post-frame stage's clock. The Verilator harness (lirs.engine_rtl) defines LIRS_SIM_IDLE_GATE so
    // that a stage waiting for a frame costs no simulation time: 16 cycles after STATUS went idle no state
    // of the stage that a later record or cycle depends on changes any more, so its clock stops until a
    // descriptor or a reset comes (a clock gate: enable latched while clk is low). Records and cycle
    // counts are the same either way (tests/test_cpp_engines.py); synthesis and the cocotb benches
    // clock the stage with clk.
    wire post_clk;
`ifdef LIRS_SIM_IDLE_GATE
    reg  [4:0] idle_n;
    reg        post_run;
    always @(posedge clk) idle_n <= (busy || rst) ? 5'd0 : idle_n + {4'd0, !idle_n[4]};
    always @(negedge clk) post_run <= !idle_n[4] || desc_valid || rst;
    assign post_clk = clk & post_run;
`else
    assign post_clk = clk;
`endif

    post_frame #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS), .N_LINES(N_LINES), .MAX_PARTS(MAX_PARTS),
                 .REMC(REMC)) post (
        .clk(post_clk), .rst(rst),
        .desc_valid(desc_valid), .desc_ready(desc_ready),
        .desc_frame_id(desc_frame_id), .desc_flags(desc_flags), .desc_width(desc_width),
        .desc_height(desc_height), .desc_n_runs(desc_n_runs),
        .desc_y_f(desc_y_f),
        .cfg_addr(page_addr), .cfg_data(page_data), .rd_addr(rd_addr), .rd_data(rd_data), .rd_release(rd_release),
        .m_axis_rec_tdata(m_axis_rec_tdata), .m_axis_rec_tvalid(m_axis_rec_tvalid),
        .m_axis_rec_tready(m_axis_rec_tready), .m_axis_rec_tlast(m_axis_rec_tlast), .busy(busy));

endmodule
`default_nettype wire
