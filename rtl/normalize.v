`default_nettype none
// normalize (SPEC 5) of three signed W-bit values by a common power of two, with
// ref = max |v_i|: o_i = v_i >> k (k >= 0) or v_i << -k, k = bitlen(ref) - 29, so that the largest
// output has its leading one at bit 28. (bitlen(max |v_i|) = bitlen(OR |v_i|), so no wide compare.)
// For two values pass v2 = 0; for [A - C, -2B, T] max |v_i| = T, the reference of axis_angle.
// Sequential, done 11 cycles after start: |v_i| in two half-width steps, a two-level leading-one
// tree, and o_i = ((v_i << 29) >>> bitlen)[29:0] in a 16-step and a 1-step stage.
module normalize #(
    parameter W = 107
) (
    input  wire                clk,
    input  wire                rst,
    input  wire                start,
    input  wire signed [W-1:0] v0,
    input  wire signed [W-1:0] v1,
    input  wire signed [W-1:0] v2,
    output reg                 done,
    output reg  signed [29:0]  o0,
    output reg  signed [29:0]  o1,
    output reg  signed [29:0]  o2
);
    generate
        if (W < 16) begin : bad_W
            invalid_parameter_W u();
        end
    endgenerate

    localparam H   = W / 2;                   // split of the absolute value
    localparam G   = (W + 15) / 16;           // 16-bit groups of the leading-one search
    localparam SHW = $clog2(W + 1);           // bitlen(ref) <= W

    function [4:0] bitlen4(input [3:0] x);
        bitlen4 = x[3] ? 5'd4 : x[2] ? 5'd3 : x[1] ? 5'd2 : {4'd0, x[0]};
    endfunction
    function [4:0] bitlen16(input [15:0] x);
        bitlen16 = (|x[15:12]) ? 5'd12 + bitlen4(x[15:12]) :
                   (|x[11:8])  ? 5'd8 + bitlen4(x[11:8]) :
                   (|x[7:4])   ? 5'd4 + bitlen4(x[7:4]) : bitlen4(x[3:0]);
    endfunction

    reg         [3:0]   cyc;                  // 0 idle, 1..11 schedule below
    reg signed  [W-1:0] v0_r, v1_r, v2_r;    // rotated once per step of the two per-value phases
    wire                step = (cyc >= 4'd1 && cyc <= 4'd3) || (cyc >= 4'd7 && cyc <= 4'd9);
    reg         [W-1:0] ref_or;               // OR of |v_i|

    // cycles 1-3: low half of |v_j| (j = cyc - 1, in v0_r), and both candidates of the high half (with
    // and without the low half's carry, each a carry chain of its own); cycles 2-4: the carry picks
    // one, OR into ref_or
    wire signed [W-1:0]   va  = v0_r;
    wire        [H:0]     lo  = {1'b0, va[W-1] ? ~va[H-1:0] : va[H-1:0]} + {{H{1'b0}}, va[W-1]};
    wire        [W-H-1:0] hc  = va[W-1] ? ~va[W-1:H] : va[W-1:H];
    reg         [H-1:0]   lo_r;
    reg         [W-H-1:0] hi_r, hi1_r;                              // hc, hc + 1
    reg                   cy_r;
    wire        [W-H-1:0] hi = cy_r ? hi1_r : hi_r;

    // cycle 5: bitlen per 16-bit group; cycle 6: the highest non-empty group
    reg  [16*G-1:0] ref_ext;
    always @* begin
        ref_ext = {16 * G{1'b0}};
        ref_ext[W-1:0] = ref_or;
    end
    reg  [4:0]      gbl [0:G-1];
    reg  [SHW-1:0]  sh;
    reg  [31:0]     sh_n;
    integer g, gq;                       // one loop variable per always block
    always @* begin
        sh_n = 32'd0;
        for (g = 0; g < G; g = g + 1)
            if (gbl[g] != 5'd0) sh_n = g * 16 + {27'd0, gbl[g]};
    end

    // cycles 7-9: shift v_j (j = cyc - 7, in v0_r) by the multiple-of-16 part; cycles 8-10: the rest
    wire signed [W+28:0] xs  = {v0_r, 29'd0};
    wire signed [W+28:0] ys  = xs >>> {sh[SHW-1:4], 4'd0};
    reg         [44:0]   ys_r;
    wire        [29:0]   o_n = ys_r[{2'b0, sh[3:0]} +: 30];

    always @(posedge clk) begin
        if (rst) begin
            cyc  <= 4'd0;
            done <= 1'b0;
        end else begin
            done <= (cyc == 4'd11);
            if (start) cyc <= 4'd1;
            else if (cyc == 4'd11) cyc <= 4'd0;
            else if (cyc != 4'd0) cyc <= cyc + 4'd1;
        end
        if (start) begin
            v0_r   <= v0;
            v1_r   <= v1;
            v2_r   <= v2;
            ref_or <= {W{1'b0}};
        end else if (step) begin
            v0_r <= v1_r;
            v1_r <= v2_r;
            v2_r <= v0_r;
        end
        if (cyc >= 4'd1 && cyc <= 4'd3) begin
            lo_r  <= lo[H-1:0];
            cy_r  <= lo[H];
            hi_r  <= hc;
            hi1_r <= hc + {{(W - H - 1){1'b0}}, 1'b1};
        end
        if (cyc >= 4'd2 && cyc <= 4'd4) ref_or <= ref_or | {hi, lo_r};
        if (cyc == 4'd5)
            for (gq = 0; gq < G; gq = gq + 1) gbl[gq] <= bitlen16(ref_ext[16 * gq +: 16]);
        if (cyc == 4'd6) sh <= sh_n[SHW-1:0];
        if (cyc >= 4'd7 && cyc <= 4'd9) ys_r <= ys[44:0];
        if (cyc == 4'd8) o0 <= o_n;
        if (cyc == 4'd9) o1 <= o_n;
        if (cyc == 4'd10) o2 <= o_n;
    end

    generate
        if (W > 16) begin : unused_hi
            wire unused = &{1'b0, ys[W+28:45], sh_n[31:SHW]};
        end else begin : unused_sh
            wire unused = &{1'b0, sh_n[31:SHW]};
        end
    endgenerate
endmodule
`default_nettype wire
