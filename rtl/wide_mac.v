`default_nettype none
// Sequential wide multiply-accumulate on one 18x18 signed multiplier (mult18):
// acc = (first ? 0 : acc) +- a * b modulo 2^(17 lacc), operands of up to LA and LB limbs. A chain of
// ops (first ... last) accumulates a sum of products; its last op emits the accumulator, sign-extended
// above limb lacc - 1, with the op's tag on res (res_valid pulse).
//
// Operands are split into 17-bit limbs, the top one signed with 18 bits (limbs i < la - 1 unsigned),
// so an la-limb operand holds 17 la + 1 signed bits. The accumulator is built column by column
// (product scanning): column k sums the limb products a_i b_j with i + j = k, the old accumulator limb
// and the carry of column k - 1, keeps 17 bits and carries the rest (signed) on. One product or one
// empty column per cycle: an op takes la * lb + max(0, lacc - la - lb + 1) cycles, ops issue back to
// back (op_ready), and the result follows its op's last step by 6 cycles.
// Pipeline: limb select | multiply (2) | negate | add old limb | column sum (the only loop) | result.
module wide_mac #(
    parameter LA   = 6,
    parameter LB   = 3,
    parameter LACC = 7,
    parameter TAGW = 4
) (
    input  wire                     clk,
    input  wire                     rst,
    input  wire                     op_valid,
    output wire                     op_ready,
    input  wire signed [17*LA:0]    op_a,
    input  wire signed [17*LB:0]    op_b,
    input  wire [2:0]               op_la,      // 1..LA
    input  wire [2:0]               op_lb,      // 1..LB
    input  wire [2:0]               op_lacc,    // 3..LACC (the old limb is read before the last write lands)
    input  wire                     op_neg,
    input  wire                     op_first,
    input  wire                     op_last,
    input  wire [TAGW-1:0]          op_tag,
    output reg                      res_valid,
    output reg  signed [17*LACC-1:0] res,
    output reg  [TAGW-1:0]          res_tag,
    output wire                     idle
);
    generate
        if (LA < 1 || LA > 7) begin : bad_LA
            invalid_parameter_LA u();
        end
        if (LB < 1 || LB > 7) begin : bad_LB
            invalid_parameter_LB u();
        end
        if (LACC < 3 || LACC > 7) begin : bad_LACC
            invalid_parameter_LACC u();
        end
    endgenerate

    // ---- step sequencer: the current step (column k, limbs i + j = k, i up to ihi, col_end: the
    // column's last step) is held in registers; the first step of the next column is prepared from k
    reg                  act;
    reg signed [17*LA:0] a_r;
    reg signed [17*LB:0] b_r;
    reg [2:0]            la_r, lb_r, lacc_r, k, i, j, ihi;
    reg                  empty, first_step, col_end, last_col, neg_r, clr_r, emit_r;
    reg [TAGW-1:0]       tag_r;

    wire [2:0] kn      = k + 3'd1;
    wire [2:0] ilo_n   = (kn + 3'd1 > lb_r) ? kn + 3'd1 - lb_r : 3'd0;
    wire [2:0] ihi_n   = (kn + 3'd1 < la_r) ? kn : la_r - 3'd1;
    wire       op_end  = act && col_end && last_col;
    assign op_ready = !act || op_end;

    always @(posedge clk) begin
        if (rst) begin
            act <= 1'b0;
        end else if (op_valid && op_ready) begin              // column 0: the single product a_0 b_0
            act        <= 1'b1;
            a_r        <= op_a;
            b_r        <= op_b;
            la_r       <= op_la;
            lb_r       <= op_lb;
            lacc_r     <= op_lacc;
            neg_r      <= op_neg;
            clr_r      <= op_first;
            emit_r     <= op_last;
            tag_r      <= op_tag;
            k          <= 3'd0;
            i          <= 3'd0;
            j          <= 3'd0;
            ihi        <= 3'd0;
            empty      <= 1'b0;
            first_step <= 1'b1;
            col_end    <= 1'b1;
            last_col   <= 1'b0;
        end else if (act) begin
            if (op_end) act <= 1'b0;
            first_step <= col_end;
            if (col_end) begin
                k        <= kn;
                i        <= ilo_n;
                j        <= kn - ilo_n;
                ihi      <= ihi_n;
                empty    <= ilo_n > ihi_n;
                col_end  <= ilo_n >= ihi_n;
                last_col <= (kn == lacc_r - 3'd1);
            end else begin
                i       <= i + 3'd1;
                j       <= j - 3'd1;
                col_end <= (i + 3'd1 == ihi);
            end
        end
    end

    // ---- stage 1: limbs (an 18-bit window per limb: bit 17 is the sign when it is the top limb)
    reg  [17:0] a_raw, b_raw;
    integer q, qk;                       // one loop variable per always block
    always @* begin
        a_raw = 18'd0;
        b_raw = 18'd0;
        for (q = 0; q < LA; q = q + 1)
            if ({29'd0, i} == q) a_raw = a_r[17 * q +: 18];
        for (q = 0; q < LB; q = q + 1)
            if ({29'd0, j} == q) b_raw = b_r[17 * q +: 18];
    end
    wire signed [17:0] al = empty ? 18'sd0 : (i == la_r - 3'd1) ? a_raw : {1'b0, a_raw[16:0]};
    wire signed [17:0] bl = empty ? 18'sd0 : (j == lb_r - 3'd1) ? b_raw : {1'b0, b_raw[16:0]};
    wire signed [35:0] p2;                 // al * bl two cycles later
    mult18 u_mul (.clk(clk), .a(al), .b(bl), .p(p2));
    reg         s1, f1, l1, z1, n1, c1, e1;
    reg [2:0]   k1;
    reg [TAGW-1:0] g1;
    always @(posedge clk) begin
        s1 <= act && !rst;
        f1 <= first_step;                  // first step of the column: add the old limb
        l1 <= col_end;                     // last step of the column: write the limb
        z1 <= (k == 3'd0) && first_step;   // first step of the op: no carry in
        n1 <= neg_r;
        c1 <= clr_r;
        e1 <= emit_r && op_end;
        k1 <= k;
        g1 <= tag_r;
    end

    // ---- stage 2: product; stage 3: sign, and the old accumulator limb; stage 4: their sum
    reg signed [36:0] p3;
    reg        [16:0] lim3;
    reg signed [37:0] p4;
    reg         s2, f2, l2, z2, n2, c2, e2, s3, l3, z3, e3, s4, l4, e4;
    reg [2:0]   k2, k3, k4;
    reg [TAGW-1:0] g2, g3, g4;
    reg [17*LACC-1:0] acc;
    reg [16:0]        acc_k2;
    always @* begin
        acc_k2 = 17'd0;
        for (qk = 0; qk < LACC; qk = qk + 1)
            if ({29'd0, k2} == qk) acc_k2 = acc[17 * qk +: 17];
    end
    always @(posedge clk) begin
        s2 <= s1 && !rst;
        {f2, l2, z2, n2, c2, e2, k2, g2} <= {f1, l1, z1, n1, c1, e1, k1, g1};
        s3 <= s2 && !rst;
        p3 <= n2 ? -{p2[35], p2} : {p2[35], p2};
        lim3 <= (f2 && !c2) ? acc_k2 : 17'd0;
        {l3, z3, e3, k3, g3} <= {l2, z2, e2, k2, g2};
        s4 <= s3 && !rst;
        p4 <= {p3[36], p3} + {21'd0, lim3};
        {l4, e4, k4, g4} <= {l3, e3, k3, g3};
    end

    // ---- stage 5: column sum, limb write; stage 6: the result, sign-extended above its top limb.
    // The carry c is cleared as the first step of an op enters stage 4 (no carry in), so the loop
    // c -> c_new -> c has no gate in front of its adder.
    reg  signed [39:0] c;
    wire signed [39:0] c_new = c + {{2{p4[37]}}, p4};
    reg                e5;
    reg  [2:0]         k5;
    reg  [TAGW-1:0]    g5;
    reg  [17*LACC-1:0] res_n;
    reg                sgn;
    integer m, mw;                       // one loop variable per always block
    always @* begin
        sgn = 1'b0;
        for (m = 0; m < LACC; m = m + 1)
            if ({29'd0, k5} == m) sgn = acc[17 * m + 16];
        for (m = 0; m < LACC; m = m + 1)
            res_n[17 * m +: 17] = (m <= {29'd0, k5}) ? acc[17 * m +: 17] : {17{sgn}};
    end
    always @(posedge clk) begin
        e5        <= s4 && e4 && !rst;
        k5        <= k4;
        g5        <= g4;
        res_valid <= e5 && !rst;
        if (s4 && l4)
            for (mw = 0; mw < LACC; mw = mw + 1)
                if ({29'd0, k4} == mw) acc[17 * mw +: 17] <= c_new[16:0];
        if (s3 && z3) c <= 40'sd0;
        else if (s4) c <= l4 ? c_new >>> 17 : c_new;
        if (e5) begin
            res     <= res_n;
            res_tag <= g5;
        end
    end

    assign idle = !act && !s1 && !s2 && !s3 && !s4 && !e5;
endmodule
`default_nettype wire
