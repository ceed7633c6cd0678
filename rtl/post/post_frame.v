// SPDX-License-Identifier: Apache-2.0
`default_nettype none
`include "lirs_layout.vh"
// The post-frame stage (SPEC 4): the engine post_seq runs the program of post_frame.lst once per closed
// frame; this module gives it its ports and events.
//
//   input ports   desc.*  the descriptor of the frame, which the stream holds until free_descriptor
//                 part.*  part_label's counts, from label_parts on
//   output ports  rec.*   the record buffer of result_pack
//   events        take_frame (waits for a descriptor; latches what part_label needs: n_runs, runs_full,
//                 y_f and MIN_BLOB from the frame's page), free_descriptor (desc_ready: the stream may
//                 close the next frame; the line-table port now reads this frame's bank), label_parts
//                 (part_label on the bank), take_part (the next kept part: its root for the walks, its
//                 cut flag into V_CUT, and table_walk's moments pass; nothing once the parts are done),
//                 walk_overlap and walk_split (a table_walk pass over the part), take_run (REMC: the
//                 part's next run, a table_walk run pass), release_table
//                 (rd_release: the bank is free), send_record (result_pack sends the record; waits for a
//                 free record buffer)
// Every port is 16-bit limbs at the addresses of lirs/program/ports.py (post_ports.vh); fields narrower
// than their limbs read as zero-extended. REMC = 1 runs the program built with REMC (SPEC 4.10), with
// 11-bit addresses.
module post_frame (clk, rst, desc_valid, desc_ready, desc_frame_id, desc_flags, desc_width, desc_height,
                   desc_n_runs, desc_y_f, cfg_addr, cfg_data, rd_addr, rd_data, rd_release, m_axis_rec_tdata,
                   m_axis_rec_tvalid, m_axis_rec_tready, m_axis_rec_tlast, busy);
    parameter MAX_W     = 2048;
    parameter MAX_H     = 2048;
    parameter MAX_RUNS  = 4096;
    parameter N_LINES   = 2;
    parameter MAX_PARTS = 16;
    parameter REMC      = 0;
`include "lirs_widths.vh"
`include "post_ports.vh"
`include "post_frame_prog.vh"
`include "post_frame_remc_prog.vh"
    // the build's program and register-file image (the REMC build's are the larger)
    localparam SEQ_AW    = REMC ? POST_REMC_AW : POST_AW;
    localparam SEQ_DEPTH = REMC ? POST_REMC_PROG_DEPTH : POST_PROG_DEPTH;
    localparam SEQ_REGS  = REMC ? POST_REMC_REGS_DEPTH : POST_REGS_DEPTH;
    localparam SEQ_PW    = REMC ? POST_REMC_PW : POST_PW;
    localparam PROG_BITS = POST_REMC_PROG_DEPTH * POST_REMC_PW, REGS_BITS = POST_REMC_REGS_DEPTH * 16;
    /* verilator lint_off WIDTHEXPAND */              // the default build's, zero-extended to that size
    localparam [PROG_BITS-1:0] BASE_PROG = POST_PROG;
    localparam [REGS_BITS-1:0] BASE_REGS = POST_REGS;
    /* verilator lint_on WIDTHEXPAND */
    localparam [PROG_BITS-1:0] ANY_PROG = REMC ? POST_REMC_PROG : BASE_PROG;
    localparam [REGS_BITS-1:0] ANY_REGS = REMC ? POST_REMC_REGS : BASE_REGS;
    localparam [SEQ_DEPTH*SEQ_PW-1:0] SEQ_PROG = ANY_PROG[SEQ_DEPTH*SEQ_PW-1:0];
    localparam [SEQ_REGS*16-1:0]      SEQ_INIT = ANY_REGS[SEQ_REGS*16-1:0];

    input  wire              clk;
    input  wire              rst;
    input  wire              desc_valid;
    output reg               desc_ready;
    input  wire [15:0]       desc_frame_id;
    input  wire [15:0]       desc_flags;
    input  wire [15:0]       desc_width;
    input  wire [15:0]       desc_height;
    input  wire [RW-1:0]     desc_n_runs;
    input  wire [YW-1:0]     desc_y_f;
    output wire [5:0]        cfg_addr;         // the frame's register page (lirs_regs): {word, half}
    input  wire [15:0]       cfg_data;         // ... two cycles after the address
    output wire [RW-1:0]     rd_addr;
    input  wire [YW+2*XW-1:0] rd_data;
    output reg               rd_release;
    output wire [31:0]       m_axis_rec_tdata;
    output wire              m_axis_rec_tvalid;
    input  wire              m_axis_rec_tready;
    output wire              m_axis_rec_tlast;
    output reg               busy;

    lirs_check_params #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS), .N_LINES(N_LINES),
                        .MAX_PARTS(MAX_PARTS)) u_check ();
    localparam [3:0] LINES = N_LINES[3:0];
    localparam [3:0] E_TAKE = 4'd0, E_FREE = 4'd1, E_LABEL = 4'd2, E_PART = 4'd3, E_WALK_OV = 4'd4, E_WALK = 4'd5,
                     E_RELEASE = 4'd6, E_SEND = 4'd7, E_RUN = 4'd8;
    localparam AW = $clog2(MAX_RUNS);
    localparam PW = $clog2(MAX_PARTS + 1);
    localparam KW = $clog2((MAX_PARTS < 2) ? 2 : MAX_PARTS);
    localparam integer MIN_BLOB_AT = PIN_DESC_MIN_BLOB - PIN_PAGE_BASE;
    localparam [5:0] MIN_BLOB_PAGE = MIN_BLOB_AT[5:0];     // its {word, half} in the page

    // ---------------------------------------------------------------- the engine
    wire [SEQ_AW-1:0] in_addr, out_addr, x_ra, x_rb, x_wa;
    wire [15:0] out_data, x_da, x_db, x_wd;
    reg  [15:0] in_data;
    wire        out_we, ev_valid, ev_ready, x_we, ext_en, w_we;
    wire [SEQ_AW-1:0] w_wa;
    wire [15:0] w_wd;
    wire [3:0]  ev_code;
    post_seq #(.AW(SEQ_AW), .PROG_DEPTH(SEQ_DEPTH), .REGS_DEPTH(SEQ_REGS), .PW(SEQ_PW), .PROG(SEQ_PROG),
               .REGS(SEQ_INIT)) u_seq (
        .clk(clk), .rst(rst), .in_addr(in_addr), .in_data(in_data), .out_we(out_we), .out_addr(out_addr),
        .out_data(out_data), .ev_valid(ev_valid), .ev_code(ev_code), .ev_ready(ev_ready),
        .ext_en(ext_en), .ext_ra(x_ra), .ext_rb(x_rb), .ext_da(x_da), .ext_db(x_db), .ext_we(x_we),
        .ext_wa(x_wa), .ext_wd(x_wd));

    // ---------------------------------------------------------------- input ports (three cycles)
    // the descriptor's limbs, as the stream holds them from take_frame to free_descriptor (the program
    // reads no port after free_descriptor; lirs.program.machine checks it); zero limbs cost nothing.
    // The registers latched at the frame's SOF are ports from PIN_PAGE_BASE: its page in lirs_regs,
    // {word address, half} (post_ports.vh).
    wire         cfg_hit = (in_addr[SEQ_AW-1:6] == PIN_PAGE_BASE[SEQ_AW-1:6]);
    reg          tk_on;                                 // take_frame reads MIN_BLOB from the page
    assign       cfg_addr = tk_on ? MIN_BLOB_PAGE : in_addr[5:0];
    wire [PW-1:0] pl_parts;
    wire [15:0]  pl_specks, pl_dropped;
    reg  [16*16-1:0] dflat;
    always @* begin
        dflat = {16 * 16{1'b0}};
        dflat[16*PIN_DESC_FRAME_ID +: 16]      = desc_frame_id;
        dflat[16*PIN_DESC_FLAGS +: 16]         = desc_flags;
        dflat[16*PIN_DESC_WIDTH +: 16]         = desc_width;
        dflat[16*PIN_DESC_HEIGHT +: 16]        = desc_height;
        dflat[16*PIN_DESC_N_LINES +: 4]        = LINES;
        dflat[16*PIN_DESC_CENT_W +: 5]         = CENT_W[4:0];
        dflat[16*PIN_PART_PARTS +: PW]         = pl_parts;
        dflat[16*PIN_PART_SPECKS +: 16]        = pl_specks;
        dflat[16*PIN_PART_PARTS_DROPPED +: 16] = pl_dropped;
    end
    // three registered steps: the address decoded (the descriptor has 16 limbs at most), the selected
    // limb of each group of 4, the limb
    reg  [15:0]  in_sel;
    reg  [63:0]  in_grp, in_grp_n;
    reg  [15:0]  in_or;
    reg  [1:0]   cfg_on;                                // cfg_hit beside the page's two cycles
    integer      l, g, k;                               // one loop variable per always block
    always @* begin
        in_grp_n = 64'd0;
        for (l = 0; l < 16; l = l + 1)
            in_grp_n[16*(l/4) +: 16] = in_grp_n[16*(l/4) +: 16] | (dflat[16*l +: 16] & {16{in_sel[l]}});
    end
    always @* begin
        in_or = 16'd0;
        for (g = 0; g < 4; g = g + 1) in_or = in_or | in_grp[16*g +: 16];
        if (cfg_on[1]) in_or = in_or | cfg_data;
    end
    always @(posedge clk) begin
        for (k = 0; k < 16; k = k + 1) in_sel[k] <= !cfg_hit && (in_addr[5:0] == k[5:0]);
        in_grp  <= in_grp_n;
        cfg_on  <= {cfg_on[0], cfg_hit};
        in_data <= in_or;
    end

    // ---------------------------------------------------------------- events
    wire walk_done, send_ok, pl_done;
    reg  walk_go, walk_started, ev_ok;
    reg  [RW-1:0] n_runs;                              // the frame's, for part_label and the walks
    reg           runs_full;
    reg  [YW-1:0] y_f;
    reg  [15:0]   min_blob;
    reg  [1:0]    tk_n;                                // take_frame: the page's two cycles
    reg           tk_done, pl_go, pl_started;
    // take_part: the kept list's word kp two cycles after its address, then the cut flag into V_CUT
    // through the engine's write port, then the moments pass
    reg  [PW-1:0] kp;                                 // the next kept part
    reg  [2:0]    pt_n;
    reg           pt_on, pt_mom, cut_we;
    reg  [AW-1:0] part_root;
    wire [AW-1:0] kp_root;
    wire          kp_cut;
    reg           kp_cut_q;
    assign ev_ready = ev_ok;                           // registered: nothing reaches the engine's sequencer
    wire ev_done = ev_valid && ev_ok;
    wire run_ev = REMC && ev_code == E_RUN;
    wire walk_ev = ev_code == E_WALK_OV || ev_code == E_WALK || run_ev || (ev_code == E_PART && pt_mom);
    assign ext_en = walk_started || cut_we;            // the engine waits in the event meanwhile
    assign x_we = w_we || cut_we;                      // table_walk's write port and the flag's are
    assign x_wa = w_wa | (cut_we ? V_CUT[SEQ_AW-1:0] : {SEQ_AW{1'b0}}); // zero while idle
    assign x_wd = w_wd | {15'd0, cut_we && kp_cut_q};
    always @(posedge clk) begin
        ev_ok <= ev_valid && !ev_ok && !rst &&
                 ((ev_code == E_TAKE) ? tk_done :
                  (ev_code == E_LABEL) ? pl_started && pl_done && !pl_go :
                  (ev_code == E_PART) ? pt_on && pt_n == 3'd4 && (!pt_mom || (walk_started && walk_done && !walk_go)) :
                  (ev_code == E_WALK_OV || ev_code == E_WALK || run_ev) ? walk_started && walk_done && !walk_go :
                  (ev_code == E_SEND) ? send_ok : 1'b1);
        // take_frame: the descriptor's run count, overflow line and the page's MIN_BLOB
        tk_on <= ev_valid && ev_code == E_TAKE && desc_valid && !tk_done && !rst && !(tk_on && tk_n == 2'd3);
        tk_n  <= tk_on ? tk_n + 2'd1 : 2'd0;
        if (tk_on && tk_n == 2'd3) begin
            min_blob  <= cfg_data;
            n_runs    <= desc_n_runs;
            runs_full <= desc_flags[`LIRS_FLAG_RUNS_FULL];
            y_f       <= desc_y_f;
        end
        if (rst || ev_done) tk_done <= 1'b0;
        else if (tk_on && tk_n == 2'd3) tk_done <= 1'b1;
        // label_parts
        pl_go <= ev_valid && ev_code == E_LABEL && !pl_started && !pl_go && !rst;
        if (rst || ev_done) pl_started <= 1'b0;
        else if (pl_go) pl_started <= 1'b1;
        if (ev_done && ev_code == E_LABEL) kp <= {PW{1'b0}};
        // take_part: count 0..4 (the list's latency, the flag's write), then the pass if a part is left
        if (rst || ev_done) begin
            pt_on  <= 1'b0;
            pt_n   <= 3'd0;
        end else if (ev_valid && ev_code == E_PART) begin
            pt_on <= 1'b1;
            if (pt_on && pt_n != 3'd4) pt_n <= pt_n + 3'd1;
        end
        if (ev_valid && ev_code == E_PART && !pt_on) pt_mom <= (kp != pl_parts);
        if (pt_on && pt_n == 3'd2) begin
            part_root <= kp_root;
            kp_cut_q  <= pt_mom && kp_cut;
        end
        cut_we <= pt_on && pt_n == 3'd3 && !rst;
        if (ev_done && ev_code == E_PART && pt_mom) kp <= kp + 1'b1;
        walk_go <= ev_valid && walk_ev && !walk_started && !walk_go && !rst &&
                   (ev_code != E_PART || (pt_on && pt_n == 3'd4));
        if (rst || ev_done) walk_started <= 1'b0;
        else if (walk_go) walk_started <= 1'b1;
        desc_ready <= ev_done && ev_code == E_FREE && !rst;
        rd_release <= ev_done && ev_code == E_RELEASE && !rst;
    end

    wire [RW-1:0] w_rd_addr, pl_rd_addr;
    wire [AW-1:0] rd_root;
    assign rd_addr = pl_done ? w_rd_addr : pl_rd_addr;
    part_label #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS), .MAX_PARTS(MAX_PARTS)) u_label (
        .clk(clk), .rst(rst), .start(pl_go), .n_runs(n_runs), .min_blob(min_blob), .runs_full(runs_full),
        .y_f(y_f), .done(pl_done), .tb_addr(pl_rd_addr), .tb_data(rd_data), .parts(pl_parts),
        .specks(pl_specks), .dropped(pl_dropped), .kp_addr(kp[KW-1:0]), .kp_root(kp_root), .kp_cut(kp_cut),
        .rt_addr(w_rd_addr[AW-1:0]), .rt_root(rd_root));

    table_walk #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS), .RF_AW(SEQ_AW)) u_walk (
        .clk(clk), .rst(rst), .start(walk_go), .with_overlap(ev_code == E_WALK_OV), .moments(ev_code == E_PART),
        .run(run_ev),
        .n_runs(n_runs), .part_root(part_root),
        .rd_addr(w_rd_addr), .rd_data(rd_data), .rd_root(rd_root), .done(walk_done), .rf_ra(x_ra), .rf_rb(x_rb),
        .rf_da(x_da), .rf_db(x_db), .rf_we(w_we), .rf_wa(w_wa), .rf_wd(w_wd));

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
