// SPDX-License-Identifier: Apache-2.0
`default_nettype none
`include "lirs_layout.vh"
// post_frame on a line table the test fills through a write port (the streaming stage's bank, without
// the streaming stage); the descriptor and the record stream are post_frame's own ports; the registers
// latched at SOF (lirs_regs' page of the frame) come from desc_alpha .. desc_min_blob: a half of a
// register word two cycles after its address; with REMC, desc_remc holds the matrix (a11 in the low
// word .. a32).
module tb_post_frame (clk, rst, we_run, wa_run, wd_run, desc_valid, desc_ready, desc_frame_id, desc_flags,
                      desc_width, desc_height, desc_n_runs, desc_y_f, desc_alpha, desc_iter_limit, desc_eq_thr,
                      desc_cs_thr, desc_iso_thr, desc_min_area, desc_ref_angle, desc_min_blob, desc_remc, rd_release,
                      m_axis_rec_tdata, m_axis_rec_tvalid, m_axis_rec_tready, m_axis_rec_tlast, busy);
    parameter MAX_W     = 2048;
    parameter MAX_H     = 2048;
    parameter MAX_RUNS  = 4096;
    parameter N_LINES   = 2;
    parameter MAX_PARTS = 16;
    parameter REMC      = 0;
`include "lirs_widths.vh"
    input  wire              clk, rst, we_run, desc_valid, m_axis_rec_tready;
    input  wire [RW-1:0]     wa_run, desc_n_runs;
    input  wire [YW+2*XW-1:0] wd_run;
    output wire              desc_ready, rd_release, m_axis_rec_tvalid, m_axis_rec_tlast, busy;
    input  wire [15:0]       desc_frame_id, desc_flags, desc_width, desc_height;
    input  wire [YW-1:0]     desc_y_f;
    input  wire [23:0]       desc_alpha, desc_ref_angle;
    input  wire [15:0]       desc_min_blob;
    input  wire [7:0]        desc_iter_limit;
    input  wire [16:0]       desc_eq_thr, desc_cs_thr, desc_iso_thr;
    input  wire [31:0]       desc_min_area;
    input  wire [8*32-1:0]   desc_remc;
    output wire [31:0]       m_axis_rec_tdata;

    wire [RW-1:0]      rd_addr;
    wire [YW+2*XW-1:0] rd_data;
    wire [5:0]  cfg_addr;
    reg  [5:0]  cfg_a;
    reg  [31:0] cfg_word;
    reg  [15:0] cfg_data;
    always @* begin
        case ({3'd0, cfg_a[5:1]})
            `LIRS_REG_ALPHA >> 2:      cfg_word = {8'd0, desc_alpha};
            `LIRS_REG_ITER_LIMIT >> 2: cfg_word = {24'd0, desc_iter_limit};
            `LIRS_REG_EQ_THR >> 2:     cfg_word = {15'd0, desc_eq_thr};
            `LIRS_REG_CS_THR >> 2:     cfg_word = {15'd0, desc_cs_thr};
            `LIRS_REG_ISO_THR >> 2:    cfg_word = {15'd0, desc_iso_thr};
            `LIRS_REG_MIN_AREA >> 2:   cfg_word = desc_min_area;
            `LIRS_REG_REF_ANGLE >> 2:  cfg_word = {8'd0, desc_ref_angle};
            `LIRS_REG_MIN_BLOB >> 2:   cfg_word = {16'd0, desc_min_blob};
            `LIRS_REG_REMC_A11 >> 2:   cfg_word = desc_remc[32 * 0 +: 32];
            `LIRS_REG_REMC_A12 >> 2:   cfg_word = desc_remc[32 * 1 +: 32];
            `LIRS_REG_REMC_A13 >> 2:   cfg_word = desc_remc[32 * 2 +: 32];
            `LIRS_REG_REMC_A21 >> 2:   cfg_word = desc_remc[32 * 3 +: 32];
            `LIRS_REG_REMC_A22 >> 2:   cfg_word = desc_remc[32 * 4 +: 32];
            `LIRS_REG_REMC_A23 >> 2:   cfg_word = desc_remc[32 * 5 +: 32];
            `LIRS_REG_REMC_A31 >> 2:   cfg_word = desc_remc[32 * 6 +: 32];
            `LIRS_REG_REMC_A32 >> 2:   cfg_word = desc_remc[32 * 7 +: 32];
            default:                   cfg_word = 32'd0;
        endcase
    end
    always @(posedge clk) begin
        cfg_a    <= cfg_addr;
        cfg_data <= cfg_a[0] ? cfg_word[31:16] : cfg_word[15:0];
    end
    sdp_ram #(.DEPTH(1 << RW), .DW(YW + 2 * XW)) table_ram (
        .clk(clk), .we(we_run), .waddr(wa_run), .wdata(wd_run), .raddr(rd_addr), .rdata(rd_data));

    post_frame #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS), .N_LINES(N_LINES), .MAX_PARTS(MAX_PARTS),
                 .REMC(REMC)) dut (
        .clk(clk), .rst(rst), .desc_valid(desc_valid), .desc_ready(desc_ready), .desc_frame_id(desc_frame_id),
        .desc_flags(desc_flags), .desc_width(desc_width), .desc_height(desc_height), .desc_n_runs(desc_n_runs),
        .desc_y_f(desc_y_f),
        .cfg_addr(cfg_addr), .cfg_data(cfg_data), .rd_addr(rd_addr), .rd_data(rd_data), .rd_release(rd_release),
        .m_axis_rec_tdata(m_axis_rec_tdata), .m_axis_rec_tvalid(m_axis_rec_tvalid),
        .m_axis_rec_tready(m_axis_rec_tready), .m_axis_rec_tlast(m_axis_rec_tlast), .busy(busy));
endmodule
`default_nettype wire
