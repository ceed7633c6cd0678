// SPDX-License-Identifier: Apache-2.0
`default_nettype none
`include "lirs_layout.vh"
// frame_ctrl (SPEC 3.1) with binarize (3.2) folded in as one comparator: AXI4-Stream video framing,
// x/y counters, the stream faults and the latch of the stream-side registers at SOF. An accepted beat
// is registered, framed in the next cycle and becomes one registered event for moment_acc and
// line_table (two cycles after the beat). Closed frames keep their descriptor fields (frame id,
// flags, geometry) in a slot per line-table bank.
//
// Banks alternate from frame to frame (line_table's allocator), so a SOF that cuts the open line
// always cuts a line of bank ~ev_bank.
module frame_ctrl (clk, rst, s_axis_video_tdata, s_axis_video_tvalid, s_axis_video_tready,
                  s_axis_video_tuser, s_axis_video_tlast, cfg_ctrl, cfg_threshold, cfg_frame_h,
                  next_bank, next_free, alloc, ev_sof, ev_bank, ev_pix, ev_part, ev_x, ev_y, ev_eol,
                  ev_cut, ev_cut_y, ev_close, desc_sel, desc_frame_id, desc_flags, desc_width, desc_height,
                  in_frame, dropped);
    parameter MAX_W    = 2048;
    parameter MAX_H    = 2048;
    parameter MAX_RUNS = 4096;  // unused here: lirs_widths.vh takes all three sizes
`include "lirs_widths.vh"

    input  wire          clk;
    input  wire          rst;
    input  wire [7:0]    s_axis_video_tdata;
    input  wire          s_axis_video_tvalid;
    output wire          s_axis_video_tready;
    input  wire          s_axis_video_tuser;
    input  wire          s_axis_video_tlast;
    input  wire [0:0]    cfg_ctrl;
    input  wire [7:0]    cfg_threshold;
    input  wire [15:0]   cfg_frame_h;
    input  wire          next_bank;   // bank the next frame gets
    input  wire          next_free;   // ... and it is free
    output wire          alloc;       // a SOF beat is accepted: next_bank is taken
    output reg           ev_sof;      // the beat opened a frame in bank ev_bank
    output reg           ev_bank;     // bank of the beat's frame
    output reg           ev_pix;      // the beat is the accepted pixel (ev_x, ev_y)
    output reg           ev_part;     // ... and a part pixel
    output reg  [XW-1:0] ev_x;
    output reg  [YW-1:0] ev_y;
    output reg           ev_eol;      // line ev_y (< MAX_H) ends with the beat
    output reg           ev_cut;      // before the beat, line ev_cut_y of bank ~ev_bank ended cut
    output reg  [YW-1:0] ev_cut_y;
    output reg  [1:0]    ev_close;    // per bank: its frame closed with the beat
    input  wire          desc_sel;    // bank whose descriptor fields are output
    output wire [15:0]   desc_frame_id;
    output wire [15:0]   desc_flags;  // no_sof, bad_line, oversize, truncated
    output wire [15:0]   desc_width;
    output wire [15:0]   desc_height;
    output wire          in_frame;
    output reg  [31:0]   dropped;
    localparam WC = $clog2(MAX_W + 1);           // x and y clamped at MAX_W, MAX_H
    localparam HC = $clog2(MAX_H + 1);
    localparam [WC-1:0] W_MAX = MAX_W[WC-1:0];
    localparam [HC-1:0] H_MAX = MAX_H[HC-1:0];

    // Descriptor slots, one per bank.
    reg [15:0]   s_id     [0:1];
    reg [3:0]    s_flags  [0:1];     // {truncated, oversize, no_sof, bad_line}
    reg [WC-1:0] s_w      [0:1];
    reg [HC-1:0] s_h      [0:1];

    // Acceptance. Only a SOF beat can wait: for a free bank (SPEC 7). CTRL, THRESHOLD and FRAME_H are
    // latched with the accepted beat (lirs_regs latches the post-frame registers).
    wire beat = s_axis_video_tvalid & s_axis_video_tready;
    assign s_axis_video_tready = ~rst & (~s_axis_video_tuser | next_free);
    assign alloc = beat & s_axis_video_tuser;

    reg        a_v, a_sof, a_last, a_bank, a_pol, a_fh_nz, a_fh_one, a_fh_two;
    reg [7:0]  a_data, a_thr;
    reg [15:0] a_fh_m2;
    always @(posedge clk) begin
        a_v      <= beat;                    // no beat is accepted during reset
        a_sof    <= alloc;                   // an accepted SOF: one flip-flop for its many loads
        a_last   <= s_axis_video_tlast;
        a_data   <= s_axis_video_tdata;
        a_bank   <= next_bank;
        a_pol    <= cfg_ctrl[0];
        a_thr    <= cfg_threshold;
        a_fh_nz  <= (cfg_frame_h != 16'd0);
        a_fh_one <= (cfg_frame_h == 16'd1);
        a_fh_two <= (cfg_frame_h == 16'd2);
        a_fh_m2  <= cfg_frame_h - 16'd2;
    end

    // Framing of the registered beat. Every decision is one comparison of registers: the counters
    // are kept both saturating at 65535 (x, y: line lengths, FRAME_H) and clamped at MAX_W, MAX_H
    // (xc, yc: acceptance, oversize, geometry).
    reg          open;               // a frame is open
    reg          bank;               // its bank
    reg [15:0]   x, y;               // beats of the current line, complete lines
    reg [WC-1:0] xc;
    reg [HC-1:0] yc;
    reg          x_nz;               // x != 0
    reg          y_z;                // y == 0: line 0
    reg [15:0]   wref_m1;            // length of line 0, minus 1 (valid once y > 0) ...
    reg          wref_max;           // ... which saturated at 65535
    reg [WC-1:0] lim;                // min(length of line 0, MAX_W): accepted pixels of later lines
    reg          bad, over, nosof;   // flags of the open frame
    reg          pend_nosof;         // beats were dropped since the last SOF
    reg [15:0]   next_id;
    reg [15:0]   fh_m2;              // latched FRAME_H - 2, FRAME_H != 0, THRESHOLD, POLARITY
    reg          fh_nz;
    reg          last;               // the current line is line FRAME_H - 1
    reg [7:0]    thr;
    reg          pol;

    // The beat as pixel (x, y) of its frame; a SOF beat is pixel (0, 0) under the new registers.
    wire          pix     = a_sof | (a_v & open);
    wire          eol     = pix & a_last;
    wire          cur     = a_sof ? a_bank : bank;
    wire          line0   = a_sof | y_z;
    wire          x_full  = (xc == W_MAX);
    wire          y_full  = (yc == H_MAX);
    wire          accept  = a_sof | (~y_full & (y_z ? ~x_full : (xc < lim)));
    wire [15:0]   x_inc   = (x == 16'hFFFF) ? x : x + 16'd1;
    wire [15:0]   y_inc   = (y == 16'hFFFF) ? y : y + 16'd1;
    wire [WC-1:0] xc_inc  = x_full ? xc : xc + 1'b1;
    wire [HC-1:0] yc_inc  = y_full ? yc : yc + 1'b1;
    // the line length x + 1 (saturating) equals line 0's
    wire          len_ok  = wref_max ? (x[15:1] == 15'h7FFF) : (x == wref_m1);
    // binarize under the frame's registers, or the new ones for a SOF (two comparators: the choice
    // comes after the carry chains)
    wire          part    = a_sof ? (a_data >= a_thr) ^ a_pol : (a_data >= thr) ^ pol;
    wire          bad_cur   = (~a_sof & bad) | (eol & ~line0 & ~len_ok);
    wire          over_cur  = ~a_sof & (over | x_full | y_full);
    wire          nosof_cur = a_sof ? pend_nosof : nosof;
    // FRAME_H lines complete
    wire          close_eol = eol & (a_sof ? a_fh_one : fh_nz & last);

    // A SOF closes the open frame first (SPEC 3.1.1); a cut line counts as a bad line.
    wire          close_sof = a_sof & open;
    wire          cut       = close_sof & x_nz;

    // Closed frames: flags and geometry, registered, go to the slot in the next cycle (the
    // descriptor is valid two cycles after the close event). A SOF beat may close two frames.
    reg          cs_v, cs_bank, ce_v, ce_bank;
    reg [3:0]    cs_flags, ce_flags;
    reg [WC-1:0] cs_w, ce_w;
    reg [HC-1:0] cs_h, ce_h;
    always @(posedge clk) begin
        if (rst) begin
            cs_v <= 1'b0;
            ce_v <= 1'b0;
        end else begin
            cs_v <= close_sof;
            ce_v <= close_eol;
        end
        cs_bank  <= bank;
        cs_flags <= {fh_nz, over, nosof, bad | x_nz};
        cs_w     <= y_z ? xc : lim;
        cs_h     <= x_nz ? yc_inc : yc;
        ce_bank  <= cur;
        ce_flags <= {1'b0, over_cur, nosof_cur, bad_cur};
        ce_w     <= a_sof ? {{(WC - 1){1'b0}}, 1'b1} : y_z ? xc_inc : lim;
        ce_h     <= a_sof ? {{(HC - 1){1'b0}}, 1'b1} : yc_inc;
        if (a_sof) s_id[a_bank] <= next_id;
        if (cs_v) begin
            s_flags[cs_bank] <= cs_flags;
            s_w[cs_bank]     <= cs_w;
            s_h[cs_bank]     <= cs_h;
        end
        if (ce_v) begin
            s_flags[ce_bank] <= ce_flags;
            s_w[ce_bank]     <= ce_w;
            s_h[ce_bank]     <= ce_h;
        end
    end

    // The counters step with every pixel of a frame. They need no reset: until a SOF opens a frame
    // (open is reset) no pixel reads them, and the SOF loads them.
    always @(posedge clk)
        if (pix) begin
            if (eol) begin
                x  <= 16'd0;
                xc <= {WC{1'b0}};
            end else begin
                x  <= a_sof ? 16'd1 : x_inc;
                xc <= a_sof ? {{(WC - 1){1'b0}}, 1'b1} : xc_inc;
            end
            if (eol | a_sof) begin                                // a SOF beat is line 0 (line 1 after it if eol)
                y  <= a_sof ? {15'd0, eol} : y_inc;
                yc <= a_sof ? {{(HC - 1){1'b0}}, eol} : yc_inc;
            end
        end

    always @(posedge clk) begin
        if (rst) begin
            open       <= 1'b0;
            pend_nosof <= 1'b0;
            next_id    <= 16'd0;
            dropped    <= 32'd0;
        end else if (a_v) begin
            if (!pix) begin
                dropped    <= dropped + 32'd1;
                pend_nosof <= 1'b1;
            end else begin
                if (a_sof) begin
                    bank       <= a_bank;
                    next_id    <= next_id + 16'd1;
                    pend_nosof <= 1'b0;
                    fh_m2      <= a_fh_m2;
                    fh_nz      <= a_fh_nz;
                    thr        <= a_thr;
                    pol        <= a_pol;
                end
                nosof <= nosof_cur;
                bad   <= bad_cur;
                over  <= over_cur;
                open  <= ~close_eol;
                x_nz  <= ~eol;
                y_z   <= line0 & ~eol;
                if (eol) begin
                    last <= a_sof ? a_fh_two : (y == fh_m2);     // line y + 1 is line FRAME_H - 1
                    if (line0) begin
                        wref_m1  <= a_sof ? 16'd0 : x;
                        wref_max <= ~a_sof & (x[15:1] == 15'h7FFF);
                        lim      <= a_sof ? {{(WC - 1){1'b0}}, 1'b1} : xc_inc;
                    end
                end else if (a_sof) begin
                    last <= a_fh_one;
                end
            end
        end
    end

    always @(posedge clk) begin
        if (rst) begin
            ev_sof   <= 1'b0;
            ev_pix   <= 1'b0;
            ev_part  <= 1'b0;
            ev_eol   <= 1'b0;
            ev_cut   <= 1'b0;
            ev_close <= 2'b00;
        end else begin
            ev_sof   <= a_sof;
            ev_pix   <= pix & accept;
            ev_part  <= pix & accept & part;
            ev_eol   <= eol & (a_sof | ~y_full);
            ev_cut   <= cut & ~y_full;
            ev_close <= {(close_sof & bank) | (close_eol & cur), (close_sof & ~bank) | (close_eol & ~cur)};
        end
        ev_bank  <= cur;
        ev_x     <= a_sof ? {XW{1'b0}} : x[XW-1:0];
        ev_y     <= a_sof ? {YW{1'b0}} : y[YW-1:0];
        ev_cut_y <= y[YW-1:0];
    end

    wire [3:0]  fl = s_flags[desc_sel];
    reg  [15:0] flags;
    always @* begin
        flags = 16'd0;
        flags[`LIRS_FLAG_BAD_LINE]  = fl[0];
        flags[`LIRS_FLAG_NO_SOF]    = fl[1];
        flags[`LIRS_FLAG_OVERSIZE]  = fl[2];
        flags[`LIRS_FLAG_TRUNCATED] = fl[3];
    end
    assign desc_flags      = flags;
    assign desc_frame_id   = s_id[desc_sel];
    assign desc_width      = {{(16 - WC){1'b0}}, s_w[desc_sel]};
    assign desc_height     = {{(16 - HC){1'b0}}, s_h[desc_sel]};
    assign in_frame        = open;
endmodule
`default_nettype wire
