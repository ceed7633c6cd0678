`default_nettype none
// run_split (SPEC 4.5) of one candidate line: per-run P/Q split of the runs the table walk feeds.
//
// load: D = S N, CN = C N and K_c = S m10 + C (m01 - N c) of the walk's first row c. Two floor
// divisions give the DDA step CN = qc D + rc and q_c, r_c with K_c = q_c D + r_c (0 <= r < D), ready
// Q_W + 2 cycles after load (one more when side B starts at c + b_off = c + 1). Then per side (A: rows c, c-1, ...; B: rows c + b_off, +1, ...) the DDA holds
// q_y = floor(K_y / D), r_y for the row of the run presented, K_{y-1} = K_y + CN, K_{y+1} = K_y - CN;
// f_step moves it one row on after the cycle. A run [xa, xb] of row y splits into
//   P (F > 0): [xa, min(xb, q - (r == 0))],  on the line (F = 0): x = q if r == 0,  Q: the rest.
// Only P and the on-line pixels are summed: Q = table - P - Z is formed by the caller from the
// moments (the table holds every part pixel when it is complete).
// Outputs: per side g = N_P and u = sum over P of (y - y_last) (running: u -= dir * g per row step),
// so that Y_P = sum_s (y_last_s g_s + u_s) with y_last the side's last row; X_P, N_Z, X_Z, Y_Z.
module run_split (clk, rst, load, ld_d, ld_cn, ld_k, ld_boff, ready, f_valid, f_xa, f_xb, f_y, f_step,
                  g, u, xp, nz, xz, yz, idle);
    parameter MAX_W = 2048;
    parameter MAX_H = 2048;
    localparam XW   = $clog2(MAX_W);
    localparam YW   = $clog2(MAX_H);
    localparam NW   = XW + YW + 1;
    localparam MW10 = 2 * XW + YW + 1;
    localparam MW01 = XW + 2 * YW + 1;
    localparam D_W  = NW + 19;                                         // D = S N
    localparam CN_W = NW + 20;                                         // C N, signed
    localparam K_W  = 21 + ((NW + YW > MW10) ? NW + YW : MW10);        // K_y, signed
    localparam Q_W  = 21 + ((XW > YW) ? XW : YW);                      // q_y, signed
    localparam UW   = NW + YW + 1;
    localparam CW   = XW + 2;                                          // q clamped to [-1, 2^XW]

    input  wire                  clk;
    input  wire                  rst;
    input  wire                  load;
    input  wire [D_W-1:0]        ld_d;
    input  wire signed [CN_W-1:0] ld_cn;
    input  wire signed [K_W-1:0] ld_k;
    input  wire                  ld_boff;
    output reg                   ready;
    input  wire [1:0]            f_valid;      // per side (bit 0 A, bit 1 B): a run is presented
    input  wire [2*XW-1:0]       f_xa;
    input  wire [2*XW-1:0]       f_xb;
    input  wire [2*YW-1:0]       f_y;
    input  wire [1:0]            f_step;       // the side's row advances after this cycle
    output wire [2*NW-1:0]       g;
    output wire [2*UW-1:0]       u;
    output reg  [MW10-1:0]       xp;
    output reg  [NW-1:0]         nz;
    output reg  [MW10-1:0]       xz;
    output reg  [MW01-1:0]       yz;
    output wire                  idle;

    // ---- initialisation, two divisions at once: qc, rc = divmod(CN, D) (|qc| = |C / S| < 2^19) and
    // q_c, r_c = divmod(K_c, D); then side B one row down if b_off
    reg  [D_W-1:0]        d, rc, dmr;                                  // dmr = D - rc
    reg  signed [Q_W-1:0] qc, qc1;                                     // qc1 = qc + 1
    reg                   busy_i, boff, div_go, step_b0;
    reg  signed [CN_W-1:0] cn_l;
    reg  signed [K_W-1:0] k_l;
    wire                  cn_done, k_done, cn_busy, k_busy;
    wire signed [19:0]    cn_q;
    wire [D_W-1:0]        cn_r;
    wire signed [Q_W-1:0] k_q;
    wire [D_W-1:0]        k_r;
    divider #(.NUM_W(CN_W), .DEN_W(D_W), .QUO_W(19)) u_div_cn (
        .clk(clk), .rst(rst), .start(div_go), .num(cn_l), .den(d),
        .done(cn_done), .busy(cn_busy), .quo(cn_q), .rem(cn_r));
    divider #(.NUM_W(K_W), .DEN_W(D_W), .QUO_W(Q_W - 1)) u_div_k (
        .clk(clk), .rst(rst), .start(div_go), .num(k_l), .den(d),
        .done(k_done), .busy(k_busy), .quo(k_q), .rem(k_r));
    wire                   init_dda = busy_i && k_done;                // both sides take q_c, r_c

    always @(posedge clk) begin
        div_go  <= 1'b0;
        step_b0 <= 1'b0;
        if (rst) begin
            busy_i <= 1'b0;
            ready  <= 1'b0;
        end else if (load) begin
            d      <= ld_d;
            cn_l   <= ld_cn;
            k_l    <= ld_k;
            boff   <= ld_boff;
            busy_i <= 1'b1;
            ready  <= 1'b0;
            div_go <= 1'b1;
        end else begin
            if (cn_done) begin                                         // always before k_done
                qc  <= {{(Q_W - 20){cn_q[19]}}, cn_q};
                qc1 <= {{(Q_W - 20){cn_q[19]}}, cn_q} + 1'b1;
                rc  <= cn_r;
                dmr <= d - cn_r;
            end
            if (init_dda) begin
                busy_i  <= 1'b0;
                step_b0 <= boff;
                ready   <= !boff;
            end
            if (step_b0) ready <= 1'b1;
        end
    end

    // ---- per side: DDA and the run pipeline (1 clamp, 2-3 end of P, 4 count and sum, 5 counts, 6 x-sum)
    genvar s;
    generate
        for (s = 0; s < 2; s = s + 1) begin : sd
            reg signed [Q_W-1:0] q;
            reg        [D_W-1:0] r;
            // row step: A (s = 0) K += CN, B (s = 1) K -= CN
            wire [D_W:0] r_p  = {1'b0, r} + {1'b0, rc};
            wire [D_W:0] r_m  = {1'b0, r} - {1'b0, rc};
            wire [D_W:0] r_pd = {1'b0, r} - {1'b0, dmr};               // r + rc - D
            wire [D_W:0] r_md = {1'b0, r} + {1'b0, dmr};               // r - rc + D
            wire         wrap = (s == 0) ? !r_pd[D_W] : r_m[D_W];
            wire [D_W:0] r_n  = (s == 0) ? (wrap ? r_pd : r_p) : (wrap ? r_md : r_m);
            wire signed [Q_W-1:0] q_1 = (s == 0) ? q + qc : q - qc;
            wire signed [Q_W-1:0] q_2 = (s == 0) ? q + qc1 : q - qc1;
            wire signed [Q_W-1:0] q_n = wrap ? q_2 : q_1;
            wire         step = f_step[s] || (s == 1 && step_b0);
            always @(posedge clk) begin
                if (init_dda) begin
                    q <= k_q;
                    r <= k_r;
                end else if (step) begin
                    q <= q_n;
                    r <= r_n[D_W-1:0];
                end
            end

            wire                 q_lo = q[Q_W-1] && !(&q);             // q < -1
            wire                 q_hi = !q[Q_W-1] && ((|q[Q_W-2:XW+1]) || (q[XW] && (|q[XW-1:0])));
            wire signed [CW-1:0] qcl  = q_lo ? {CW{1'b1}} : q_hi ? {2'b01, {XW{1'b0}}} : q[CW-1:0];
            reg                  v1, st1, z1;
            reg        [XW-1:0]  xa1, xb1;
            reg        [YW-1:0]  y1;
            reg signed [CW-1:0]  q1;
            always @(posedge clk) begin
                v1  <= f_valid[s] && !rst;
                st1 <= f_step[s] && !rst;
                xa1 <= f_xa[XW * s +: XW];
                xb1 <= f_xb[XW * s +: XW];
                y1  <= f_y[YW * s +: YW];
                z1  <= (r == {D_W{1'b0}});                             // x = q lies on the line
                q1  <= qcl;
            end

            // stage 2: t = last x of P; the on-line pixel
            wire signed [CW-1:0] xa_s = {2'b00, xa1};
            wire signed [CW-1:0] xb_s = {2'b00, xb1};
            reg                  v2, st2, on2;
            reg signed [CW-1:0]  t2, xa2, xb2;
            reg        [XW-1:0]  qx2;
            reg        [YW-1:0]  y2;
            always @(posedge clk) begin
                v2  <= v1 && !rst;
                st2 <= st1 && !rst;
                t2  <= q1 - {{(CW - 1){1'b0}}, z1};
                xa2 <= xa_s;
                xb2 <= xb_s;
                on2 <= v1 && z1 && (q1 >= xa_s) && (q1 <= xb_s);
                qx2 <= q1[XW-1:0];
                y2  <= y1;
            end

            // stage 3: the end of P in the run
            reg                  v3, st3, on3;
            reg signed [CW-1:0]  hi3, xa3;
            reg        [XW-1:0]  qx3;
            reg        [YW-1:0]  y3;
            always @(posedge clk) begin
                v3  <= v2 && !rst;
                st3 <= st2 && !rst;
                hi3 <= (xb2 < t2) ? xb2 : t2;
                xa3 <= xa2;
                on3 <= on2;
                qx3 <= qx2;
                y3  <= y2;
            end

            // stage 4: count and x-sum of P (the product x 2 follows at stage 6)
            wire signed [CW-1:0] cnt  = hi3 - xa3 + 1;
            wire signed [CW-1:0] sum2 = hi3 + xa3;
            wire                 has  = v3 && (hi3 >= xa3);
            reg                  v4, st4, on4;
            reg        [XW:0]    cnt4, sp4;
            reg        [XW-1:0]  qx4;
            reg        [YW-1:0]  y4;
            always @(posedge clk) begin
                v4   <= v3 && !rst;
                st4  <= st3 && !rst;
                cnt4 <= has ? cnt[XW:0] : {(XW + 1){1'b0}};
                sp4  <= has ? sum2[XW:0] : {(XW + 1){1'b0}};
                on4  <= on3;
                qx4  <= qx3;
                y4   <= y3;
            end
            wire signed [35:0]   prod6;                                // 2 * sum of x over P
            mult18 u_mul (.clk(clk), .a({{(17 - XW){1'b0}}, sp4}), .b({{(17 - XW){1'b0}}, cnt4}), .p(prod6));

            // stage 5: counts; the row step one stage later, so that g includes the step's run
            reg                   v5, st5;
            reg        [NW-1:0]   g_r;
            reg signed [UW-1:0]   u_r;
            always @(posedge clk) begin
                v5  <= v4 && !rst;
                st5 <= st4 && !rst;
                if (load) begin
                    g_r <= {NW{1'b0}};
                    u_r <= {UW{1'b0}};
                end else begin
                    g_r <= g_r + {{(NW - XW - 1){1'b0}}, cnt4};
                    if (st5) u_r <= (s == 0) ? u_r + {{(UW - NW){1'b0}}, g_r} : u_r - {{(UW - NW){1'b0}}, g_r};
                end
            end
            assign g[NW * s +: NW] = g_r;
            assign u[UW * s +: UW] = u_r;
            wire unused = &{1'b0, cnt[CW-1:XW+1], sum2[CW-1:XW+1], r_n[D_W], prod6[35:2*XW+2], prod6[0]};
        end
    endgenerate

    wire [MW10-1:0] xz_a = sd[0].on4 ? {{(MW10 - XW){1'b0}}, sd[0].qx4} : {MW10{1'b0}};
    wire [MW10-1:0] xz_b = sd[1].on4 ? {{(MW10 - XW){1'b0}}, sd[1].qx4} : {MW10{1'b0}};
    wire [MW01-1:0] yz_a = sd[0].on4 ? {{(MW01 - YW){1'b0}}, sd[0].y4} : {MW01{1'b0}};
    wire [MW01-1:0] yz_b = sd[1].on4 ? {{(MW01 - YW){1'b0}}, sd[1].y4} : {MW01{1'b0}};
    always @(posedge clk) begin
        if (load) begin
            xp <= {MW10{1'b0}};
            nz <= {NW{1'b0}};
            xz <= {MW10{1'b0}};
            yz <= {MW01{1'b0}};
        end else begin
            xp <= xp + {{(MW10 - 2 * XW - 1){1'b0}}, sd[0].prod6[2*XW+1:1]}
                     + {{(MW10 - 2 * XW - 1){1'b0}}, sd[1].prod6[2*XW+1:1]};
            nz <= nz + {{(NW - 1){1'b0}}, sd[0].on4} + {{(NW - 1){1'b0}}, sd[1].on4};
            xz <= xz + xz_a + xz_b;
            yz <= yz + yz_a + yz_b;
        end
    end

    // idle: no run in stages 1-6, registered from what enters them, so that no wide OR sits in front
    // of the caller's control logic
    reg idle_r;
    always @(posedge clk)
        idle_r <= rst || !(f_valid[0] || sd[0].v1 || sd[0].v2 || sd[0].v3 || sd[0].v4 || sd[0].v5 ||
                           f_valid[1] || sd[1].v1 || sd[1].v2 || sd[1].v3 || sd[1].v4 || sd[1].v5);
    assign idle = idle_r;
    wire unused = &{1'b0, cn_busy, k_busy};
endmodule
`default_nettype wire
