// SPDX-License-Identifier: Apache-2.0
`default_nettype none
`include "lirs_layout.vh"
// The post-frame stage (SPEC 4): the engine post_seq runs the program of post_frame.lst once per closed
// frame; this module gives it its ports and events.
//
//   input ports   desc.*  the descriptor of the frame, which the stream holds until free_descriptor
//                 walk.*  the sums of the last table_walk pass
//   output ports  rec.*   the record buffer of result_pack
//                 walk.*  the line and the mirror centre of the next table_walk pass
//   events        take_frame (waits for a descriptor), free_descriptor (desc_ready: the stream may close
//                 the next frame; the line-table port now reads this frame's bank), walk_overlap and
//                 walk_split (a table_walk pass), release_table (rd_release: the bank is free),
//                 send_record (result_pack sends the record; waits for a free record buffer)
// Every port is 16-bit limbs at the addresses of lirs/program/ports.py (post_ports.vh); fields narrower
// than their limbs read as zero-extended.
module post_frame (clk, rst, desc_valid, desc_ready, desc_frame_id, desc_flags, desc_width, desc_height,
                   desc_n_runs, desc_m00, desc_m10, desc_m01, desc_m20, desc_m11, desc_m02, desc_m30, desc_m21,
                   desc_m12, desc_m03, desc_xmin, desc_xmax, desc_ymin, desc_ymax, cfg_addr, cfg_data, rd_addr,
                   rd_data, rd_release, m_axis_rec_tdata, m_axis_rec_tvalid, m_axis_rec_tready, m_axis_rec_tlast, busy);
    parameter MAX_W    = 2048;
    parameter MAX_H    = 2048;
    parameter MAX_RUNS = 4096;
    parameter N_LINES  = 2;
`include "lirs_widths.vh"
`include "post_ports.vh"
`include "post_frame_prog.vh"

    input  wire              clk;
    input  wire              rst;
    input  wire              desc_valid;
    output reg               desc_ready;
    input  wire [15:0]       desc_frame_id;
    input  wire [15:0]       desc_flags;
    input  wire [15:0]       desc_width;
    input  wire [15:0]       desc_height;
    input  wire [RW-1:0]     desc_n_runs;
    input  wire [NW-1:0]     desc_m00;
    input  wire [MW10-1:0]   desc_m10;
    input  wire [MW01-1:0]   desc_m01;
    input  wire [MW20-1:0]   desc_m20;
    input  wire [MW11-1:0]   desc_m11;
    input  wire [MW02-1:0]   desc_m02;
    input  wire [MW30-1:0]   desc_m30;
    input  wire [MW21-1:0]   desc_m21;
    input  wire [MW12-1:0]   desc_m12;
    input  wire [MW03-1:0]   desc_m03;
    input  wire [XW-1:0]     desc_xmin;
    input  wire [XW-1:0]     desc_xmax;
    input  wire [YW-1:0]     desc_ymin;
    input  wire [YW-1:0]     desc_ymax;
    output wire [4:0]        cfg_addr;         // the frame's register page (lirs_regs): {word, half}
    input  wire [15:0]       cfg_data;         // ... two cycles after the address
    output wire [RW-1:0]     rd_addr;
    input  wire [YW+2*XW-1:0] rd_data;
    output reg               rd_release;
    output wire [31:0]       m_axis_rec_tdata;
    output wire              m_axis_rec_tvalid;
    input  wire              m_axis_rec_tready;
    output wire              m_axis_rec_tlast;
    output reg               busy;

    lirs_check_params #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS), .N_LINES(N_LINES)) u_check ();
    localparam [3:0] LINES = N_LINES[3:0];
    localparam [2:0] E_TAKE = 3'd0, E_FREE = 3'd1, E_WALK_OV = 3'd2, E_WALK = 3'd3, E_RELEASE = 3'd4,
                     E_SEND = 3'd5;

    // ---------------------------------------------------------------- the engine
    wire [9:0]  in_addr, out_addr, x_ra, x_rb, x_wa;
    wire [15:0] out_data, x_da, x_db, x_wd;
    reg  [15:0] in_data;
    wire        out_we, ev_valid, ev_ready, x_we, walking;
    wire [2:0]  ev_code;
    post_seq #(.PROG_DEPTH(POST_PROG_DEPTH), .REGS_DEPTH(POST_REGS_DEPTH), .PW(POST_PW), .PROG(POST_PROG),
               .REGS(POST_REGS)) u_seq (
        .clk(clk), .rst(rst), .in_addr(in_addr), .in_data(in_data), .out_we(out_we), .out_addr(out_addr),
        .out_data(out_data), .ev_valid(ev_valid), .ev_code(ev_code), .ev_ready(ev_ready),
        .ext_en(walking), .ext_ra(x_ra), .ext_rb(x_rb), .ext_da(x_da), .ext_db(x_db), .ext_we(x_we),
        .ext_wa(x_wa), .ext_wd(x_wd));

    // ---------------------------------------------------------------- input ports (three cycles)
    // the descriptor's limbs, as the stream holds them from take_frame to free_descriptor (the program
    // reads no port after free_descriptor; lirs.program.machine checks it); zero limbs cost nothing.
    // The registers latched at the frame's SOF are ports from PIN_PAGE_BASE: its page in lirs_regs,
    // {word address, half} (post_ports.vh).
    wire         cfg_hit = (in_addr[9:5] == PIN_PAGE_BASE[9:5]);
    assign       cfg_addr = in_addr[4:0];
    reg  [16*64-1:0] dflat;
    always @* begin
        dflat = {16 * 64{1'b0}};
        dflat[16*PIN_DESC_FRAME_ID +: 16]  = desc_frame_id;
        dflat[16*PIN_DESC_FLAGS +: 16]     = desc_flags;
        dflat[16*PIN_DESC_WIDTH +: 16]     = desc_width;
        dflat[16*PIN_DESC_HEIGHT +: 16]    = desc_height;
        dflat[16*PIN_DESC_N_RUNS +: RW]    = desc_n_runs;
        dflat[16*PIN_DESC_XMIN +: XW]      = desc_xmin;
        dflat[16*PIN_DESC_XMAX +: XW]      = desc_xmax;
        dflat[16*PIN_DESC_YMIN +: YW]      = desc_ymin;
        dflat[16*PIN_DESC_YMAX +: YW]      = desc_ymax;
        dflat[16*PIN_DESC_N_LINES +: 4]    = LINES;
        dflat[16*PIN_DESC_M00 +: NW]       = desc_m00;
        dflat[16*PIN_DESC_M10 +: MW10]     = desc_m10;
        dflat[16*PIN_DESC_M01 +: MW01]     = desc_m01;
        dflat[16*PIN_DESC_M20 +: MW20]     = desc_m20;
        dflat[16*PIN_DESC_M11 +: MW11]     = desc_m11;
        dflat[16*PIN_DESC_M02 +: MW02]     = desc_m02;
        dflat[16*PIN_DESC_M30 +: MW30]     = desc_m30;
        dflat[16*PIN_DESC_M21 +: MW21]     = desc_m21;
        dflat[16*PIN_DESC_M12 +: MW12]     = desc_m12;
        dflat[16*PIN_DESC_M03 +: MW03]     = desc_m03;
    end
    // three registered steps, each two logic levels: the address decoded (the descriptor has 64 limbs
    // at most), the selected limb of each group of 8, the limb
    reg  [63:0]  in_sel;
    reg  [127:0] in_grp, in_grp_n;
    reg  [15:0]  in_or;
    reg  [1:0]   cfg_on;                                // cfg_hit beside the page's two cycles
    integer      l, g, k;                               // one loop variable per always block
    always @* begin
        in_grp_n = 128'd0;
        for (l = 0; l < 64; l = l + 1)
            in_grp_n[16*(l/8) +: 16] = in_grp_n[16*(l/8) +: 16] | (dflat[16*l +: 16] & {16{in_sel[l]}});
    end
    always @* begin
        in_or = 16'd0;
        for (g = 0; g < 8; g = g + 1) in_or = in_or | in_grp[16*g +: 16];
        if (cfg_on[1]) in_or = in_or | cfg_data;
    end
    always @(posedge clk) begin
        for (k = 0; k < 64; k = k + 1) in_sel[k] <= !cfg_hit && (in_addr[5:0] == k[5:0]);
        in_grp  <= in_grp_n;
        cfg_on  <= {cfg_on[0], cfg_hit};
        in_data <= in_or;
    end

    // ---------------------------------------------------------------- events
    wire walk_done, send_ok;
    reg  walk_go, walk_started, ev_ok, taken;
    reg  [RW-1:0] walk_runs;
    assign ev_ready = ev_ok;                           // registered: nothing reaches the engine's sequencer
    wire ev_done = ev_valid && ev_ok;
    assign walking = walk_started;
    always @(posedge clk) begin
        ev_ok <= ev_valid && !ev_ok && !rst &&
                 ((ev_code == E_TAKE) ? desc_valid :
                  (ev_code == E_WALK_OV || ev_code == E_WALK) ? walk_started && walk_done && !walk_go :
                  (ev_code == E_SEND) ? send_ok : 1'b1);
        walk_go    <= ev_valid && (ev_code == E_WALK_OV || ev_code == E_WALK) && !walk_started && !walk_go && !rst;
        if (rst || ev_done) walk_started <= 1'b0;
        else if (walk_go) walk_started <= 1'b1;
        desc_ready <= ev_done && ev_code == E_FREE && !rst;
        taken <= ev_done && ev_code == E_TAKE;
        if (taken) walk_runs <= desc_n_runs;           // the walks come after free_descriptor
        rd_release <= ev_done && ev_code == E_RELEASE && !rst;
    end

    table_walk #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS)) u_walk (
        .clk(clk), .rst(rst), .start(walk_go), .with_overlap(ev_code == E_WALK_OV),
        .n_runs(walk_runs),
        .rd_addr(rd_addr), .rd_data(rd_data), .done(walk_done), .rf_ra(x_ra), .rf_rb(x_rb), .rf_da(x_da),
        .rf_db(x_db), .rf_we(x_we), .rf_wa(x_wa), .rf_wd(x_wd));

    wire pack_busy;
    result_pack u_pack (
        .clk(clk), .rst(rst), .wr_en(out_we && out_addr < POUT_REC_HALVES), .wr_half(out_addr[6:0]),
        .wr_data(out_data), .send(ev_done && ev_code == E_SEND), .send_ok(send_ok), .busy(pack_busy),
        .m_axis_tdata(m_axis_rec_tdata), .m_axis_tvalid(m_axis_rec_tvalid), .m_axis_tready(m_axis_rec_tready),
        .m_axis_tlast(m_axis_rec_tlast));

    // busy unless the engine waits for a frame and no record waits or leaves (registered: STATUS reads
    // it a cycle late, and the AXI4-Lite read path starts at a flip-flop)
    always @(posedge clk) busy <= !(ev_valid && ev_code == E_TAKE && !desc_valid) || pack_busy;
endmodule
`default_nettype wire
