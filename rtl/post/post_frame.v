// SPDX-License-Identifier: Apache-2.0
`default_nettype none
`include "lirs_layout.vh"
// The post-frame stage (SPEC 4): the engine post_seq runs the program of post_frame.lst once per closed
// frame; this module gives it its ports and events.
//
//   input ports   desc.*  the descriptor of the frame, which the stream holds until free_descriptor
//                         (take_frame writes its moments into the register file)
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
                   desc_n_runs, desc_next, desc_limb, desc_xmin, desc_xmax, desc_ymin, desc_ymax, cfg_addr, cfg_data, rd_addr,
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
    output wire              desc_next;        // the moments, m00 .. m03 in ceil(MW / 16) limbs each:
    input  wire [15:0]       desc_limb;        // the next limb in the cycle after desc_next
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
    wire        out_we, ev_valid, ev_ready, x_we, ext_en, w_we;
    wire [9:0]  w_wa;
    wire [15:0] w_wd;
    wire [2:0]  ev_code;
    post_seq #(.PROG_DEPTH(POST_PROG_DEPTH), .REGS_DEPTH(POST_REGS_DEPTH), .PW(POST_PW), .PROG(POST_PROG),
               .REGS(POST_REGS)) u_seq (
        .clk(clk), .rst(rst), .in_addr(in_addr), .in_data(in_data), .out_we(out_we), .out_addr(out_addr),
        .out_data(out_data), .ev_valid(ev_valid), .ev_code(ev_code), .ev_ready(ev_ready),
        .ext_en(ext_en), .ext_ra(x_ra), .ext_rb(x_rb), .ext_da(x_da), .ext_db(x_db), .ext_we(x_we),
        .ext_wa(x_wa), .ext_wd(x_wd));

    // ---------------------------------------------------------------- input ports (three cycles)
    // the descriptor's limbs, as the stream holds them from take_frame to free_descriptor (the program
    // reads no port after free_descriptor; lirs.program.machine checks it); zero limbs cost nothing.
    // The registers latched at the frame's SOF are ports from PIN_PAGE_BASE: its page in lirs_regs,
    // {word address, half} (post_ports.vh).
    wire         cfg_hit = (in_addr[9:5] == PIN_PAGE_BASE[9:5]);
    assign       cfg_addr = in_addr[4:0];
    reg  [16*16-1:0] dflat;
    always @* begin
        dflat = {16 * 16{1'b0}};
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
    wire walk_done, send_ok;
    reg  walk_go, walk_started, ev_ok, taken;
    reg  [RW-1:0] walk_runs;
    assign ev_ready = ev_ok;                           // registered: nothing reaches the engine's sequencer
    wire ev_done = ev_valid && ev_ok;
    assign ext_en = walk_started || cp_we;             // the engine waits in the event meanwhile
    assign x_we = w_we || cp_we;                       // table_walk's write port and the copy's are
    assign x_wa = w_wa | cp_wa;                        // zero while idle
    assign x_wd = w_wd | cp_wd;
    always @(posedge clk) begin
        ev_ok <= ev_valid && !ev_ok && !rst &&
                 ((ev_code == E_TAKE) ? cp_done :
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

    // ---------------------------------------------------------------- take_frame
    // The descriptor's moments into their variables (V_N .. V_M03, consecutive: lirs.program.build),
    // a limb a cycle through the engine's write port: moment_acc shifts them out on desc_next, and the
    // limbs of a variable above its moment's are zeros.
    function [2:0] var_limbs(input [3:0] f);           // at the largest parameters (the program's)
        case (f)
            4'd0: var_limbs = V_N_LIMBS;   4'd1: var_limbs = V_M10_LIMBS; 4'd2: var_limbs = V_M01_LIMBS;
            4'd3: var_limbs = V_M20_LIMBS; 4'd4: var_limbs = V_M11_LIMBS; 4'd5: var_limbs = V_M02_LIMBS;
            4'd6: var_limbs = V_M30_LIMBS; 4'd7: var_limbs = V_M21_LIMBS; 4'd8: var_limbs = V_M12_LIMBS;
            default: var_limbs = V_M03_LIMBS;
        endcase
    endfunction
    localparam integer L00 = (NW + 15) / 16, L10 = (MW10 + 15) / 16, L01 = (MW01 + 15) / 16,
                       L20 = (MW20 + 15) / 16, L11 = (MW11 + 15) / 16, L02 = (MW02 + 15) / 16,
                       L30 = (MW30 + 15) / 16, L21 = (MW21 + 15) / 16, L12 = (MW12 + 15) / 16,
                       L03 = (MW03 + 15) / 16;
    function [2:0] mom_limbs(input [3:0] f);           // at this core's (moment_acc's)
        case (f)
            4'd0: mom_limbs = L00[2:0]; 4'd1: mom_limbs = L10[2:0]; 4'd2: mom_limbs = L01[2:0];
            4'd3: mom_limbs = L20[2:0]; 4'd4: mom_limbs = L11[2:0]; 4'd5: mom_limbs = L02[2:0];
            4'd6: mom_limbs = L30[2:0]; 4'd7: mom_limbs = L21[2:0]; 4'd8: mom_limbs = L12[2:0];
            default: mom_limbs = L03[2:0];
        endcase
    endfunction
    reg         cp_on, cp_done, cp_we, cp_next;        // cp_next: the limb is the moment's (desc_next)
    reg  [3:0]  cp_f;                                  // the moment
    reg  [2:0]  cp_i;                                  // its limb
    reg  [9:0]  cp_a, cp_wa;
    reg  [15:0] cp_wd;
    wire        cp_start = !cp_on && !cp_done && ev_valid && ev_code == E_TAKE && desc_valid;
    wire        cp_vend  = (cp_i == var_limbs(cp_f) - 3'd1);          // the variable's last limb
    wire        cp_more  = cp_on && !(cp_vend && cp_f == 4'd9);
    wire [3:0]  cp_f_n   = cp_f + {3'd0, cp_vend};
    wire [2:0]  cp_i_n   = cp_vend ? 3'd0 : cp_i + 3'd1;
    assign desc_next = cp_next;                        // a flip-flop: it selects in all of the snapshot
    always @(posedge clk) begin
        cp_we <= cp_on && !rst;
        cp_wa <= cp_on ? cp_a : 10'd0;
        cp_wd <= cp_next ? desc_limb : 16'd0;
        if (cp_start) begin
            cp_f <= 4'd0;
            cp_i <= 3'd0;
            cp_a <= V_N[9:0];
        end else if (cp_on) begin
            cp_f <= cp_f_n;
            cp_i <= cp_i_n;
            cp_a <= cp_a + 10'd1;
        end
        if (rst) begin
            cp_on   <= 1'b0;
            cp_next <= 1'b0;
            cp_done <= 1'b0;
        end else begin
            cp_on   <= cp_start || cp_more;
            cp_next <= cp_start || (cp_more && cp_i_n < mom_limbs(cp_f_n));   // (every moment has a limb)
            if (cp_on && !cp_more) cp_done <= 1'b1;
            else if (ev_done) cp_done <= 1'b0;
        end
    end

    table_walk #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS)) u_walk (
        .clk(clk), .rst(rst), .start(walk_go), .with_overlap(ev_code == E_WALK_OV),
        .n_runs(walk_runs),
        .rd_addr(rd_addr), .rd_data(rd_data), .done(walk_done), .rf_ra(x_ra), .rf_rb(x_rb), .rf_da(x_da),
        .rf_db(x_db), .rf_we(w_we), .rf_wa(w_wa), .rf_wd(w_wd));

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
