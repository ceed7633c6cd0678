// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// moment_acc (SPEC 3.3): the ten raw moments m_pq = sum x^p y^q over the part pixels, p + q <= 3,
// and the bounding box, and a snapshot of them that serves the descriptor.
//
// Multiplier-free: every term x^p y^q of the current pixel comes from finite differences, stepped
// in x from pixel to pixel (accepted pixels of a line are x = 0, 1, 2, ...) and in y from line to
// line, and each part pixel adds its terms to the accumulators. This equals the row-sum form of
// SPEC 3.3 (m_pq = sum_y y^q s_p(y)) exactly, keeps every adder to one carry chain of at most MW(p,q)
// bits, and makes a frame's moments final three cycles after its last pixel, so a line end or a frame
// end costs nothing. The accumulators restart at each SOF.
//
// One snapshot holds the sums of the closed frame whose descriptor is offered (desc_take: it was
// accepted). A frame closed by a SOF is copied in the SOF's cycle of stage 1, when the accumulators
// restart; a frame closed by its line end is copied once its sums are final, or, if the snapshot still
// holds the previous frame, at that frame's desc_take. No sums are lost: a SOF is accepted only when its
// line-table bank is free, so the frame two before it has been taken, and at most one frame waits.
// The moments leave the snapshot a 16-bit limb at a time (desc_limb, the next one after desc_next):
// m00 .. m03 in the order of the ports, each in ceil(MW / 16) limbs, least significant first.
module moment_acc (clk, rst, ev_sof, ev_bank, ev_pix, ev_part, ev_x, ev_y, ev_eol, ev_close, desc_take, desc_next,
                  desc_limb, desc_xmin, desc_xmax, desc_ymin, desc_ymax);
    parameter MAX_W    = 2048;
    parameter MAX_H    = 2048;
    parameter MAX_RUNS = 4096;  // unused here: lirs_widths.vh takes all three sizes
`include "lirs_widths.vh"

    input  wire            clk;
    input  wire            rst;
    input  wire            ev_sof;
    input  wire            ev_bank;
    input  wire            ev_pix;
    input  wire            ev_part;
    input  wire [XW-1:0]   ev_x;
    input  wire [YW-1:0]   ev_y;
    input  wire            ev_eol;
    input  wire [1:0]      ev_close;   // per bank: its frame closed with the event
    input  wire            desc_take;  // the offered descriptor is accepted
    input  wire            desc_next;  // the snapshot's moments shift by a limb
    output wire [15:0]     desc_limb;
    output wire [XW-1:0]   desc_xmin;
    output wire [XW-1:0]   desc_xmax;
    output wire [YW-1:0]   desc_ymin;
    output wire [YW-1:0]   desc_ymax;

    // Stage 1 registers the event and which frames closed; stage 2 steps the terms and adds the
    // pixel's terms to the accumulators and the bounding box.
    reg                t_clr, t_hit, t_pix, t_eol, t_old, t_cur;
    reg [XW-1:0]       t_x;
    reg [YW-1:0]       t_y;
    always @(posedge clk) begin
        if (rst) begin
            t_clr <= 1'b0;
            t_hit <= 1'b0;
            t_pix <= 1'b0;
            t_eol <= 1'b0;
            t_old <= 1'b0;
            t_cur <= 1'b0;
        end else begin
            t_clr <= ev_sof;
            t_hit <= ev_part;
            t_pix <= ev_pix;
            t_eol <= ev_eol;
            t_old <= ev_close[~ev_bank];           // a SOF closed the frame before its own
            t_cur <= ev_close[ev_bank];            // the event's own frame closed
        end
        t_x <= ev_x;
        t_y <= ev_y;
    end

    // Terms of the current line: y^2 += 2y+1, 2y+1 += 2; y^3 += 3y^2+3y+1, 3y^2+3y+1 += 6y+6,
    // 6y+6 += 6, stepped at each line end. Terms of the current pixel: x^2 and x^3 in the same way,
    // xy += y, x^2 y += (2x+1) y, (2x+1) y += 2y, x y^2 += y^2, stepped at each accepted pixel; a
    // line end loads the next line's first pixel (x = 0). A SOF pixel's own terms are not used (it
    // is pixel (0, 0): it only counts in m00); the SOF loads the next pixel, (1, 0) or (0, 1).
    // The registers hold the terms of the pixel in stage 2 until its event steps them.
    reg [2*YW-1:0]    y2;
    reg [YW:0]        dy2;
    reg [3*YW-1:0]    y3;
    reg [2*YW+1:0]    dy3;
    reg [YW+2:0]      ddy3;
    reg [2*XW-1:0]    x2;
    reg [XW:0]        dx2;
    reg [3*XW-1:0]    x3;
    reg [2*XW+1:0]    dx3;
    reg [XW+2:0]      ddx3;
    reg [XW+YW-1:0]   xy;
    reg [2*XW+YW-1:0] x2y;
    reg [XW+YW:0]     dx2y;
    reg [XW+2*YW-1:0] xy2;
    always @(posedge clk) begin
        if (t_eol & t_clr) begin                  // line 0 was one pixel: next is (0, 1)
            y2 <= 1; dy2 <= 3; y3 <= 1; dy3 <= 7; ddy3 <= 12;
        end else if (t_eol) begin
            y2   <= y2 + {{(YW - 1){1'b0}}, dy2};
            dy2  <= dy2 + {{(YW - 1){1'b0}}, 2'd2};
            y3   <= y3 + {{(YW - 2){1'b0}}, dy3};
            dy3  <= dy3 + {{(YW - 1){1'b0}}, ddy3};
            ddy3 <= ddy3 + {{YW{1'b0}}, 3'd6};
        end else if (t_clr) begin
            y2 <= 0; dy2 <= 1; y3 <= 0; dy3 <= 1; ddy3 <= 6;
        end

        if (t_eol) begin
            x2 <= 0; dx2 <= 1; x3 <= 0; dx3 <= 1; ddx3 <= 6;
            xy <= 0; x2y <= 0; xy2 <= 0;
            dx2y <= {{(XW + 1){1'b0}}, t_y} + 1'b1;
        end else if (t_clr) begin
            x2 <= 1; dx2 <= 3; x3 <= 1; dx3 <= 7; ddx3 <= 12;
            xy <= 0; x2y <= 0; dx2y <= 0; xy2 <= 0;
        end else if (t_pix) begin
            x2   <= x2 + {{(XW - 1){1'b0}}, dx2};
            dx2  <= dx2 + {{(XW - 1){1'b0}}, 2'd2};
            x3   <= x3 + {{(XW - 2){1'b0}}, dx3};
            dx3  <= dx3 + {{(XW - 1){1'b0}}, ddx3};
            ddx3 <= ddx3 + {{XW{1'b0}}, 3'd6};
            xy   <= xy + {{XW{1'b0}}, t_y};
            x2y  <= x2y + {{(XW - 1){1'b0}}, dx2y};
            dx2y <= dx2y + {{XW{1'b0}}, t_y, 1'b0};
            xy2  <= xy2 + {{XW{1'b0}}, y2};
        end
    end

    // One set of accumulators and one bounding box serve the open frame (pixels come one frame after
    // the other; a SOF restarts them); the moments are final three cycles after the last pixel.
    reg [MW00-1:0] a00;
    reg [MW10-1:0] a10;
    reg [MW20-1:0] a20;
    reg [MW30-1:0] a30;
    reg [MW01-1:0] a01;
    reg [MW11-1:0] a11;
    reg [MW21-1:0] a21;
    reg [MW02-1:0] a02;
    reg [MW12-1:0] a12;
    reg [MW03-1:0] a03;
    always @(posedge clk) begin
        // a SOF is pixel (0, 0), whose only nonzero term is x^0 y^0 = 1
        if (t_clr) begin
            a00 <= {{(MW00 - 1){1'b0}}, t_hit};
            a10 <= 0; a20 <= 0; a30 <= 0;
            a01 <= 0; a11 <= 0; a21 <= 0;
            a02 <= 0; a12 <= 0;
            a03 <= 0;
        end else if (t_hit) begin
            a00 <= a00 + 1'b1;
            a10 <= a10 + {{(MW10 - XW){1'b0}}, t_x};
            a20 <= a20 + {{(MW20 - 2 * XW){1'b0}}, x2};
            a30 <= a30 + {{(MW30 - 3 * XW){1'b0}}, x3};
            a01 <= a01 + {{(MW01 - YW){1'b0}}, t_y};
            a11 <= a11 + {{(MW11 - XW - YW){1'b0}}, xy};
            a21 <= a21 + {{(MW21 - 2 * XW - YW){1'b0}}, x2y};
            a02 <= a02 + {{(MW02 - 2 * YW){1'b0}}, y2};
            a12 <= a12 + {{(MW12 - XW - 2 * YW){1'b0}}, xy2};
            a03 <= a03 + {{(MW03 - 3 * YW){1'b0}}, y3};
        end
    end

    // Rows arrive in order: ymin is the first part pixel's row, ymax the last one's.
    reg          a_any;
    reg [XW-1:0] a_xmin, a_xmax;
    reg [YW-1:0] a_ymin, a_ymax;
    wire         first = ~a_any | t_clr;
    always @(posedge clk) begin
        if (t_hit) begin
            a_any <= 1'b1;
            if (first || t_x < a_xmin) a_xmin <= t_x;
            if (first || t_x > a_xmax) a_xmax <= t_x;
            if (first) a_ymin <= t_y;
            a_ymax <= t_y;
        end else if (t_clr) begin
            a_any <= 1'b0;
        end
    end

    // The snapshot: loaded from the accumulators, offered as the descriptor's sums until taken.
    reg  u_cur, a_wait, s_full;
    wire final_cur = u_cur | a_wait;                     // the accumulators hold a closed frame's sums
    wire load      = t_old | (final_cur & (~s_full | desc_take));
    always @(posedge clk) begin
        if (rst) begin
            u_cur  <= 1'b0;
            a_wait <= 1'b0;
            s_full <= 1'b0;
        end else begin
            u_cur  <= t_cur;
            a_wait <= final_cur & ~load;
            s_full <= load | (s_full & ~desc_take);
        end
    end

    // the moments limb-aligned (limbs above a moment's width are zero), and the bounding box
    localparam L00 = (MW00 + 15) / 16, L10 = (MW10 + 15) / 16, L01 = (MW01 + 15) / 16, L20 = (MW20 + 15) / 16,
               L11 = (MW11 + 15) / 16, L02 = (MW02 + 15) / 16, L30 = (MW30 + 15) / 16, L21 = (MW21 + 15) / 16,
               L12 = (MW12 + 15) / 16, L03 = (MW03 + 15) / 16;
    localparam O10 = 16 * L00, O01 = O10 + 16 * L10, O20 = O01 + 16 * L01, O11 = O20 + 16 * L20,
               O02 = O11 + 16 * L11, O30 = O02 + 16 * L02, O21 = O30 + 16 * L30, O12 = O21 + 16 * L21,
               O03 = O12 + 16 * L12, SNAP_M = O03 + 16 * L03;
    reg  [SNAP_M-1:0] m_flat, snap_m;
    always @* begin
        m_flat = {SNAP_M{1'b0}};
        m_flat[0 +: MW00]   = a00;
        m_flat[O10 +: MW10] = a10;
        m_flat[O01 +: MW01] = a01;
        m_flat[O20 +: MW20] = a20;
        m_flat[O11 +: MW11] = a11;
        m_flat[O02 +: MW02] = a02;
        m_flat[O30 +: MW30] = a30;
        m_flat[O21 +: MW21] = a21;
        m_flat[O12 +: MW12] = a12;
        m_flat[O03 +: MW03] = a03;
    end
    reg               s_any;
    reg  [XW-1:0]     s_xmin, s_xmax;
    reg  [YW-1:0]     s_ymin, s_ymax;
    // desc_next selects (a flip-flop in post_frame, load is not): the two never meet, since a descriptor
    // shifts while it is offered and before its take, and the snapshot loads while none is, or at the take
    always @(posedge clk) begin
        if (desc_next) snap_m <= snap_m >> 16;
        else if (load) snap_m <= m_flat;
        if (load) {s_any, s_xmin, s_xmax, s_ymin, s_ymax} <= {a_any, a_xmin, a_xmax, a_ymin, a_ymax};
    end
    assign desc_limb = snap_m[15:0];
    assign desc_xmin = s_any ? s_xmin : {XW{1'b0}};
    assign desc_xmax = s_any ? s_xmax : {XW{1'b0}};
    assign desc_ymin = s_any ? s_ymin : {YW{1'b0}};
    assign desc_ymax = s_any ? s_ymax : {YW{1'b0}};
endmodule
`default_nettype wire
