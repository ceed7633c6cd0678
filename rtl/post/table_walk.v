// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// table_walk (SPEC 4.5): one pass over a part's runs in the frame's line table, on the post-frame
// engine's register file (the engine waits meanwhile and lends it both read ports and its write port).
// The part is the runs whose root (part_label's lookup, beside each run read) is part_root, its first
// run: a pass starts there and skips the other parts' runs. The part's moments pass (take_part) comes
// first and notes its last run; the passes after it end there (side B, backwards, starts there).
//
// A pass splits the runs by one candidate line. The runs come in stream order (rows ascending); the
// DDA of the line, q = floor(K_y / D), r = K_y - q D in the variables walk_q and walk_r, starts at the
// first run's row and steps K_y+1 = K_y - (qc D + rc) a row at a time:
//     r -= rc;  if that borrowed: r += D;  q -= qc + borrow
// and a run [xa, xb] of row y adds its part on the side P (F > 0), [xa, min(xb, q - (r == 0))], to NP,
// XP2 (twice its x sum, (lo + hi) n) and YP, and its pixel on the line (x = q when r = 0) to NZ, XZ,
// YZ. A pass with the overlap also reads the table backwards and mirrors each run about (cx2, cy2):
// rows and intervals then ascend on both sides, and merging the two sorted lists adds the length of
// every common part to overlap (the mirror count of SPEC 4.5).
//
// A moments pass (take_part, SPEC 4.0) adds per run [a, b] on line y, n = b - a + 1, F(t) = t (t + 1) / 2:
//     N += n, m10 += (a + b) n / 2, m01 += y n, m20x6 += 2 (F(b) (2b + 1) - F(a - 1) (2a - 1)) (= 6 s2),
//     m11 += y s1, m02 += y^2 n, m30 += F(b)^2 - F(a - 1)^2, m21x6 += y 6 s2, m12 += y^2 s1, m03 += y^3 n,
// every term a sum of 16 x 16-bit products on one multiplier (mom_step), each product added into its
// moment at a limb offset as one operation; then the part's box and run count. The program divides
// m20x6 and m21x6 by 6.
//
// A run pass (take_run, REMC builds) reads the part's next run, from where the last one stopped, into
// run_y, run_xa, run_xb with run_more = 1, or writes run_more = 0 after the part's last run, and the
// next one starts at its first again (so does every pass after a moments pass).
//
// Every addition is limb-serial, a limb a cycle: read (ports A and B), add four cycles on, write the
// cycle after. The sums' additions follow each other directly; the DDA's, whose results the walk uses,
// and one on the variable just written wait until the additions before them are done.
module table_walk (clk, rst, start, with_overlap, moments, run, n_runs, part_root, rd_addr, rd_data, rd_root, done,
                   rf_ra, rf_rb, rf_da, rf_db, rf_we, rf_wa, rf_wd);
    parameter MAX_W    = 2048;
    parameter MAX_H    = 2048;
    parameter MAX_RUNS = 4096;
    parameter RF_AW    = 10;                       // the register file's addresses (post_seq's AW)
`include "lirs_widths.vh"
`include "post_ports.vh"
    localparam AW = $clog2(MAX_RUNS);              // a run's address

    input  wire               clk;
    input  wire               rst;
    input  wire               start;               // a pass (the engine waits for done)
    input  wire               with_overlap;
    input  wire               moments;             // a moments pass (with_overlap is then ignored)
    input  wire               run;                 // take_run: the part's next run (0 without REMC)
    input  wire [RW-1:0]      n_runs;
    input  wire [AW-1:0]      part_root;
    output wire [RW-1:0]      rd_addr;             // line table: {y, xb, xa} two cycles after the address,
    input  wire [YW+2*XW-1:0] rd_data;             //   and the run's root beside it
    input  wire [AW-1:0]      rd_root;
    output reg                done;                // the pass is complete (and after a reset)
    output reg  [RF_AW-1:0]         rf_ra, rf_rb;        // register file: data two cycles after the address
    input  wire [15:0]        rf_da, rf_db;
    output reg                rf_we;
    output reg  [RF_AW-1:0]         rf_wa;               // (address and data zero while no limb is out)
    output reg  [15:0]        rf_wd;

    lirs_check_params #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS)) u_check ();
    localparam CW = XW + 2;                        // signed x: -(MAX_W-1) .. 2 MAX_W
    localparam YC = YW + 2;

    // ---------------------------------------------------------------- limb-serial additions
    // X (n limbs at x) += K (a walk value, up to 32 bits) or += / -= Y (ny limbs at y, port B, extended
    // by its sign when ysg), carry c0 into limb 0; a load only reads X. The walk starts an operation by
    // its number (o_id); the next cycle decodes it.
    localparam [3:0] OP_LOAD_Q = 4'd0, OP_LOAD_R = 4'd1, OP_LOAD_CX2 = 4'd2, OP_LOAD_CY2 = 4'd3,
                     OP_R_RC = 4'd4, OP_R_D = 4'd5, OP_Q_QC = 4'd6, OP_NP = 4'd7, OP_XP2 = 4'd8, OP_YP = 4'd9,
                     OP_NZ = 4'd10, OP_XZ = 4'd11, OP_YZ = 4'd12, OP_OVERLAP = 4'd13, OP_GEN = 4'd14;
    reg         o_go;
    reg  [3:0]  o_id;
    localparam [2:0] QL = V_WALK_Q_LIMBS, RL = V_WALK_R_LIMBS, DL = V_WALK_D_LIMBS, CL = V_WALK_RC_LIMBS,
                     QCL = V_WALK_QC_LIMBS, NPL = V_NP_LIMBS, XP2L = V_XP2_LIMBS, YPL = V_YP_LIMBS,
                     NZL = V_NZ_LIMBS, XZL = V_XZ_LIMBS, YZL = V_YZ_LIMBS, OVL = V_OVERLAP_LIMBS;
    reg  [RF_AW-1:0]  u_x, u_y;                          // the operation being issued
    reg  [2:0]  u_n, u_ny, u_i;
    reg  [31:0] u_k, u_kh;                         // K, and its limbs 2 and 3 (OP_GEN only)
    reg  [RF_AW-1:0]  g_x;                               // OP_GEN: K (or -K) to g_n limbs at g_x
    reg  [2:0]  g_n;
    reg  [63:0] g_k;
    reg         g_sub, g_set;                      // OP_GEN: subtract; X = K (X's limbs read as 0)
    reg         u_reg, u_sub, u_set, u_c0, u_ysg, u_wr, u_busy;
    always @(posedge clk) begin                    // the addresses registered: the data comes three cycles
        rf_ra <= u_x + {{(RF_AW-3){1'b0}}, u_i};                //   after the limb's issue
        rf_rb <= u_y + {{(RF_AW-3){1'b0}}, u_i};
    end
    // a limb four cycles on (the register file's data registered once more, near the adder): valid,
    // first, last, its index, B beyond its limbs, B's top limb, K's limb
    reg  [3:0]  l_v, l_first, l_last, l_bx, l_bt, l_wr;
    reg  [2:0]  l_i [0:3];
    reg  [15:0] l_k [0:3];
    reg  [RF_AW-1:0]  l_wa [0:3];
    reg  [3:0]  l_reg, l_sub, l_set, l_c0, l_ysg;
    reg  [15:0] da, db;
    reg         carry, sign_b;
    always @(posedge clk) {da, db} <= {rf_da, rf_db};
    wire [15:0] opb = l_reg[3] ? (l_bx[3] ? {16{l_ysg[3] & sign_b}} : db) : l_k[3];
    wire [16:0] sum = {1'b0, l_set[3] ? 16'd0 : da} + {1'b0, l_sub[3] ? ~opb : opb} + {16'd0, l_first[3] ? l_c0[3] : carry};
    reg  [15:0] res [0:3];                         // the limbs of the last operation's result
    reg         fin2;                              // fin a cycle on: res_q below is the result's
    reg         res_z, res_c, fin;                 // all zero, carry out of the top limb, just finished
    reg         r_v, r_first, r_last;
    reg  [1:0]  r_i;
    wire        in_flight = u_busy || l_v != 4'd0 || rf_we || r_v;
    // an operation may start once the last one is issued, on the variable just written once that is done
    wire        can_issue = !u_busy && !o_go;
    reg         quiet_r;                           // nothing in flight the cycle before: then nothing is
    always @(posedge clk) quiet_r <= !in_flight && !o_go;   // now either but an o_go of that cycle
    wire        quiet = quiet_r && !o_go;
    always @(posedge clk) begin
        fin <= 1'b0;
        if (rst) begin
            u_busy <= 1'b0;
            l_v    <= 4'd0;
            rf_we  <= 1'b0;
            r_v    <= 1'b0;
        end else begin
            if (o_go) begin
                u_i    <= 3'd0;
                u_busy <= 1'b1;
                {u_reg, u_sub, u_set, u_c0, u_ysg, u_wr, u_y, u_ny, u_k, u_kh} <= {5'b00000, 1'b1, {RF_AW{1'b0}}, 3'd1, 64'd0};
                case (o_id)
                    OP_LOAD_Q:   {u_x, u_n, u_wr} <= {V_WALK_Q[RF_AW-1:0], QL, 1'b0};
                    OP_LOAD_R:   {u_x, u_n, u_wr} <= {V_WALK_R[RF_AW-1:0], RL, 1'b0};
                    OP_LOAD_CX2: {u_x, u_n, u_wr} <= {V_WALK_CX2[RF_AW-1:0], 3'd1, 1'b0};
                    OP_LOAD_CY2: {u_x, u_n, u_wr} <= {V_WALK_CY2[RF_AW-1:0], 3'd1, 1'b0};
                    OP_R_RC:     {u_x, u_n, u_reg, u_y, u_ny, u_sub, u_c0} <=
                                 {V_WALK_R[RF_AW-1:0], RL, 1'b1, V_WALK_RC[RF_AW-1:0], CL, 1'b1, 1'b1};
                    OP_R_D:      {u_x, u_n, u_reg, u_y, u_ny} <= {V_WALK_R[RF_AW-1:0], RL, 1'b1, V_WALK_D[RF_AW-1:0], DL};
                    OP_Q_QC:     {u_x, u_n, u_reg, u_y, u_ny, u_ysg, u_sub, u_c0} <=
                                 {V_WALK_Q[RF_AW-1:0], QL, 1'b1, V_WALK_QC[RF_AW-1:0], QCL, 1'b1, 1'b1, !borrow};
                    OP_NP:       {u_x, u_n, u_k} <= {V_NP[RF_AW-1:0], NPL, {{(31 - XW){1'b0}}, m_n}};
                    OP_XP2:      {u_x, u_n, u_k} <= {V_XP2[RF_AW-1:0], XP2L, px};
                    OP_YP:       {u_x, u_n, u_k} <= {V_YP[RF_AW-1:0], YPL, py};
                    OP_NZ:       {u_x, u_n, u_k} <= {V_NZ[RF_AW-1:0], NZL, 32'd1};
                    OP_XZ:       {u_x, u_n, u_k} <= {V_XZ[RF_AW-1:0], XZL, {{(32 - CW){1'b0}}, qcl}};
                    OP_YZ:       {u_x, u_n, u_k} <= {V_YZ[RF_AW-1:0], YZL, {{(32 - YW){1'b0}}, ay}};
                    OP_GEN:      {u_x, u_n, u_kh, u_k, u_sub, u_c0, u_set} <= {g_x, g_n, g_k, g_sub, g_sub, g_set};
                    default:     {u_x, u_n, u_k} <= {V_OVERLAP[RF_AW-1:0], OVL, {{(31 - CW){1'b0}}, c_len}};
                endcase
            end else if (u_busy) begin
                u_i    <= u_i + 3'd1;
                u_busy <= (u_i + 3'd1 != u_n);
            end
            l_v     <= {l_v[2:0], u_busy};
            l_first <= {l_first[2:0], u_i == 3'd0};
            l_last  <= {l_last[2:0], u_i + 3'd1 == u_n};
            l_bx    <= {l_bx[2:0], u_i >= u_ny};
            l_bt    <= {l_bt[2:0], u_i + 3'd1 == u_ny};
            l_wr    <= {l_wr[2:0], u_wr};
            l_reg   <= {l_reg[2:0], u_reg};
            l_sub   <= {l_sub[2:0], u_sub};
            l_set   <= {l_set[2:0], u_set};
            l_c0    <= {l_c0[2:0], u_c0};
            l_ysg   <= {l_ysg[2:0], u_ysg};
            if (l_v[3]) begin
                carry <= sum[16];
                res_c <= sum[16];
                if (l_bt[3]) sign_b <= db[15];
            end
            rf_we <= l_v[3] && l_wr[3];
            // the result a cycle later, from the registered limb: the operation's end for the walk
            r_v     <= l_v[3];
            r_first <= l_first[3];
            r_last  <= l_last[3];
            r_i     <= l_i[3][1:0];
            if (r_v) begin
                res[r_i] <= rf_wd;
                res_z    <= (r_first || res_z) && rf_wd == 16'd0;
                fin      <= r_last;
            end
            fin2 <= fin;
        end
        l_i[0]  <= u_i;
        l_i[1]  <= l_i[0];
        l_i[2]  <= l_i[1];
        l_i[3]  <= l_i[2];
        l_k[0]  <= (u_i == 3'd0) ? u_k[15:0] : (u_i == 3'd1) ? u_k[31:16] : (u_i == 3'd2) ? u_kh[15:0] :
                   (u_i == 3'd3) ? u_kh[31:16] : 16'd0;
        l_k[1]  <= l_k[0];
        l_k[2]  <= l_k[1];
        l_k[3]  <= l_k[2];
        l_wa[0] <= u_x + {{(RF_AW-3){1'b0}}, u_i};
        l_wa[1] <= l_wa[0];
        l_wa[2] <= l_wa[1];
        l_wa[3] <= l_wa[2];
        rf_wa   <= l_v[3] ? l_wa[3] : {RF_AW{1'b0}};           // zero between limbs: post_frame ORs the ports
        rf_wd   <= l_v[3] ? sum[15:0] : 16'd0;
    end

    // ---------------------------------------------------------------- the pass
    localparam [3:0] W_IDLE = 4'd0, W_INIT = 4'd1, W_AREAD = 4'd2, W_DDA = 4'd3, W_SPLIT = 4'd4, W_ACC = 4'd5,
                     W_BREAD = 4'd6, W_MERGE = 4'd7, W_FINISH = 4'd8, W_MOM = 4'd9, W_BOX = 4'd10, W_RUN = 4'd11;
    reg  [3:0]  st;
    reg  [2:0]  step;                              // the operation within a state
    reg         ov;
    reg  [RW-1:0] pa;                              // next A run
    reg  [RW:0]   pb;                              // next B run + 1 (the part's first: none left)
    reg  [RW-1:0] pbm;                             // pb - 1: the next B run's address
    wire [RW-1:0]      first;                       // part_root as a run index (RW is AW or AW + 1)
    generate
        if (RW > AW) begin : idx_msb
            assign first = {1'b0, part_root};
        end else begin : idx_same
            assign first = part_root;
        end
    endgenerate
    reg  [RW-1:0] p_end;                           // one past the part's last run (its moments pass)
    reg           ru, r_more;                      // a run pass; it found a run
    reg  [RW-1:0] rp;                              // the next run pass's first address, when rp_on
    reg           rp_on;
    reg  [RW-1:0] a_lim;                           // where side A ends: n_runs, or p_end after that pass
    reg         b_left;                            // pb beyond the part's first run (registered)
    always @(posedge clk) b_left <= (pb != {1'b0, first});
    // the scan: in W_AREAD (ascending) and W_BREAD (descending) the walk reads a run a cycle at sa and
    // decides on each one three cycles on (rd_q, other below), with its address and, on side A, whether
    // that was the side's end: a run of another part costs one cycle
    reg  [RW-1:0] sa, s_a0, s_a1, s_a2;
    reg  [2:0]    s_v, s_e;                        // reads in flight; their address was a_lim
    wire          scan = (st == W_AREAD) || (st == W_BREAD);
    always @(posedge clk) begin
        {s_a2, s_a1, s_a0} <= {s_a1, s_a0, sa};
        s_e <= {s_e[1:0], sa == a_lim};
    end
    assign rd_addr = sa;
    reg  [YW-1:0] ay, dy;                          // the A run's row, the DDA's row
    reg  [XW-1:0] axa, axb;
    reg           b_v;                             // side B holds a run, mirrored:
    reg  signed [YC-1:0] by;                       //   cy2 - y
    reg  signed [CW-1:0] bxa, bxb;                 //   [cx2 - xb, cx2 - xa]
    reg  [XW:0]   cx2;
    reg  [YW:0]   cy2;
    reg  signed [CW-1:0] qcl;                      // q of the DDA's row held to [-1, 2^XW]
    reg           rz, d_init, borrow;
    // the run's split: P = [xa, p_hi], the pixel on the line at qcl when z
    wire signed [CW-1:0] sxa = $signed({2'b00, axa});
    wire signed [CW-1:0] sxb = $signed({2'b00, axb});
    reg  signed [CW-1:0] qm;                       // q - (r == 0), a cycle after the DDA moved
    always @(posedge clk) qm <= qcl - $signed({{(CW - 1){1'b0}}, rz});
    reg  signed [CW-1:0] p_hi;
    reg  signed [CW:0]   n_p;
    reg           z;
    reg  [XW:0]   m_s, m_n;
    reg           m_nz;                        // m_n != 0, registered with it
    wire [31:0]   px, py;
    reg  [15:0]   sel_a, sel_b;                    // the moments pass's operands (the step's, below)
    wire          in_mom = (st == W_MOM);
    reg           mo;                              // the pass is a moments pass
    reg  [15:0]   mop_a, mop_b;                    // the moments pass's operands, registered
    always @(posedge clk) {mop_a, mop_b} <= {sel_a, sel_b};
    mult16 u_mx (.clk(clk), .a(mo ? mop_a : {{(15 - XW){1'b0}}, m_s}), .b(mo ? mop_b : {{(15 - XW){1'b0}}, m_n}),
                 .p(px));
    mult16 u_my (.clk(clk), .a({{(16 - YW){1'b0}}, ay}), .b({{(15 - XW){1'b0}}, m_n}), .p(py));
    // merge, from registers compared the cycle before: B on A's row, B ending before A (it leaves), the
    // common part's length
    wire signed [YC-1:0] ays = $signed({2'b00, ay});
    reg           b_same, b_before, c_add;
    reg  [1:0]    cmp_n;                           // cycles the comparisons have settled
    reg  signed [CW-1:0] c_lo, c_hi;
    reg  signed [CW:0]   c_len;
    always @(posedge clk) begin
        b_same   <= (by == ays);
        b_before <= (by < ays) || (by == ays && bxb < sxb);
        c_lo     <= (sxa > bxa) ? sxa : bxa;
        c_hi     <= (sxb < bxb) ? sxb : bxb;
        c_len    <= c_hi - c_lo + 1;
        c_add    <= b_same && !c_len[CW] && c_len != 0;
    end

    // ---------------------------------------------------------------- the moments pass
    // The run's values (a' = a - 1, 0 for a = 0: F(a - 1) = F(a') (2a - 1) = 0 then), then a list of steps
    // (mom_step): first the products kept as operands, s1 = (a + b) n / 2, y^2, F(b), F(a'), y n,
    // y (2b + 1), y (2a' + 1); then the terms, each product of 16 x 16 bits added (or subtracted) into its
    // moment at a limb offset, one operation each, in an order that never puts two on one moment in a
    // row (a fence waits for the write of the one before).
    reg  [5:0]    me1;                             // W_MOM: the step after the current one
    reg  [2:0]    mph;                             // a product's operands registered, issued, in flight,
                                                   // held, added (a kept one lands two cycles after its issue)
    reg  [XW:0]   mn, mu, mb1, ma1;                // n, a + b, b + 1, a' + 1
    reg  [XW-1:0] ma0;                             // a'
    reg  [XW+1:0] mb2, ma2;                        // 2b + 1, 2a' + 1
    reg  [2*XW:0] r_s1;
    reg  [2*YW-1:0] r_y2;
    reg  [2*XW-1:0] r_fb, r_fa;
    reg  [XW+YW:0]  r_yn;
    reg  [XW+YW+1:0] r_gb, r_ga;
    reg  [31:0]   p_hold;                          // the term's product
    reg  [XW-1:0] bx_min, bx_max;                  // the part's box and run count
    reg  [YW-1:0] by_min, by_max;
    reg  [RW-1:0] b_runs;
    // a step: {kind, operand a, operand b, destination (kept operand or moment), limb offset, times 2,
    // subtract, fence}; kind: 0 the end, 1 a kept product, 2 a moment plus a register, 3 a moment plus
    // a product
    localparam [1:0] K_END = 2'd0, K_KEEP = 2'd1, K_REG = 2'd2, K_TERM = 2'd3;
    localparam [3:0] V_n = 4'd0, V_m10 = 4'd1, V_m01 = 4'd2, V_m20 = 4'd3, V_m11 = 4'd4, V_m02 = 4'd5,
                     V_m30 = 4'd6, V_m21 = 4'd7, V_m12 = 4'd8, V_m03 = 4'd9;
    localparam [3:0] R_S1 = 4'd1, R_Y2 = 4'd2, R_FB = 4'd3, R_FA = 4'd4, R_YN = 4'd5, R_GB = 4'd6, R_GA = 4'd7;
    function [19:0] mom_step(input [5:0] k);       // {kind 2, a 4, b 5, dst 4, off 2, x2, sub, fence}
        case (k)
            6'd0:  mom_step = {K_KEEP, 4'd1,  5'd1,  R_S1,  2'd0, 3'b000};   // (a + b) n
            6'd1:  mom_step = {K_KEEP, 4'd2,  5'd2,  R_Y2,  2'd0, 3'b000};   // y y
            6'd2:  mom_step = {K_KEEP, 4'd3,  5'd3,  R_FB,  2'd0, 3'b000};   // b (b + 1)
            6'd3:  mom_step = {K_KEEP, 4'd4,  5'd4,  R_FA,  2'd0, 3'b000};   // a' (a' + 1)
            6'd4:  mom_step = {K_KEEP, 4'd2,  5'd1,  R_YN,  2'd0, 3'b000};   // y n
            6'd5:  mom_step = {K_KEEP, 4'd2,  5'd5,  R_GB,  2'd0, 3'b000};   // y (2b + 1)
            6'd6:  mom_step = {K_KEEP, 4'd2,  5'd6,  R_GA,  2'd0, 3'b000};   // y (2a' + 1)
            6'd7:  mom_step = {K_REG,  4'd0,  5'd0,  V_n,   2'd0, 3'b000};   // N += n
            6'd8:  mom_step = {K_REG,  4'd0,  5'd0,  V_m10, 2'd0, 3'b000};   // m10 += s1
            6'd9:  mom_step = {K_REG,  4'd0,  5'd0,  V_m01, 2'd0, 3'b000};   // m01 += y n
            6'd10: mom_step = {K_TERM, 4'd2,  5'd7,  V_m11, 2'd0, 3'b000};   // m11 += y s1
            6'd11: mom_step = {K_TERM, 4'd5,  5'd1,  V_m02, 2'd0, 3'b000};   // m02 += y^2 n
            6'd12: mom_step = {K_TERM, 4'd5,  5'd7,  V_m12, 2'd0, 3'b000};   // m12 += y^2 s1
            6'd13: mom_step = {K_TERM, 4'd5,  5'd9,  V_m03, 2'd0, 3'b000};   // m03 += y^2 (y n)
            6'd14: mom_step = {K_TERM, 4'd7,  5'd5,  V_m20, 2'd0, 3'b100};   // m20x6 += 2 F(b) (2b + 1)
            6'd15: mom_step = {K_TERM, 4'd7,  5'd11, V_m21, 2'd0, 3'b100};   // m21x6 += 2 F(b) y (2b + 1)
            6'd16: mom_step = {K_TERM, 4'd7,  5'd15, V_m30, 2'd0, 3'b000};   // m30 += F(b)^2
            6'd17: mom_step = {K_TERM, 4'd2,  5'd8,  V_m11, 2'd1, 3'b000};
            6'd18: mom_step = {K_TERM, 4'd6,  5'd1,  V_m02, 2'd1, 3'b000};
            6'd19: mom_step = {K_TERM, 4'd5,  5'd8,  V_m12, 2'd1, 3'b000};
            6'd20: mom_step = {K_TERM, 4'd5,  5'd10, V_m03, 2'd1, 3'b000};
            6'd21: mom_step = {K_TERM, 4'd8,  5'd5,  V_m20, 2'd1, 3'b100};
            6'd22: mom_step = {K_TERM, 4'd7,  5'd12, V_m21, 2'd1, 3'b100};
            6'd23: mom_step = {K_TERM, 4'd7,  5'd16, V_m30, 2'd1, 3'b100};
            6'd24: mom_step = {K_TERM, 4'd6,  5'd7,  V_m12, 2'd1, 3'b000};
            6'd25: mom_step = {K_TERM, 4'd6,  5'd9,  V_m03, 2'd1, 3'b000};
            6'd26: mom_step = {K_TERM, 4'd9,  5'd6,  V_m20, 2'd0, 3'b110};   // m20x6 -= 2 F(a') (2a' + 1)
            6'd27: mom_step = {K_TERM, 4'd8,  5'd11, V_m21, 2'd1, 3'b100};
            6'd28: mom_step = {K_TERM, 4'd8,  5'd16, V_m30, 2'd2, 3'b000};
            6'd29: mom_step = {K_TERM, 4'd6,  5'd8,  V_m12, 2'd2, 3'b000};
            6'd30: mom_step = {K_TERM, 4'd6,  5'd10, V_m03, 2'd2, 3'b000};
            6'd31: mom_step = {K_TERM, 4'd10, 5'd6,  V_m20, 2'd1, 3'b110};
            6'd32: mom_step = {K_TERM, 4'd8,  5'd12, V_m21, 2'd2, 3'b100};
            6'd33: mom_step = {K_TERM, 4'd9,  5'd17, V_m30, 2'd0, 3'b010};   // m30 -= F(a')^2
            6'd34: mom_step = {K_TERM, 4'd9,  5'd13, V_m21, 2'd0, 3'b110};   // m21x6 -= 2 F(a') y (2a' + 1)
            6'd35: mom_step = {K_TERM, 4'd9,  5'd18, V_m30, 2'd1, 3'b110};
            6'd36: mom_step = {K_TERM, 4'd9,  5'd14, V_m21, 2'd1, 3'b110};
            6'd37: mom_step = {K_TERM, 4'd10, 5'd18, V_m30, 2'd2, 3'b010};
            6'd38: mom_step = {K_TERM, 4'd10, 5'd13, V_m21, 2'd1, 3'b110};
            6'd39: mom_step = {K_TERM, 4'd10, 5'd14, V_m21, 2'd2, 3'b111};
            default: mom_step = {K_END, 18'd0};
        endcase
    endfunction
    reg  [19:0] cur;                               // the step, registered: no decode before the multiplier
    wire [19:0] cur_next = mom_step(me1);          // (from a counter one ahead: no adder before the table)
    wire [1:0]  c_kind = cur[19:18];
    wire [3:0]  c_a = cur[17:14];
    wire [4:0]  c_b = cur[13:9];
    wire [3:0]  c_dst = cur[8:5];
    wire [1:0]  c_off = cur[4:3];
    wire        c_x2 = cur[2], c_sub = cur[1], c_fence = cur[0];
    wire [31:0] y2w = {{(32 - 2 * YW){1'b0}}, r_y2};
    wire [31:0] s1w = {{(31 - 2 * XW){1'b0}}, r_s1};
    wire [31:0] ynw = {{(31 - XW - YW){1'b0}}, r_yn};
    wire [31:0] gbw = {{(30 - XW - YW){1'b0}}, r_gb};
    wire [31:0] gaw = {{(30 - XW - YW){1'b0}}, r_ga};
    wire [31:0] fbw = {{(32 - 2 * XW){1'b0}}, r_fb};
    wire [31:0] faw = {{(32 - 2 * XW){1'b0}}, r_fa};
    // the operands a step names (case: a flat multiplexer), registered before the multiplier
    always @* begin
        case (c_a)
            4'd1:    sel_a = {{(15 - XW){1'b0}}, mu};
            4'd2:    sel_a = {{(16 - YW){1'b0}}, ay};
            4'd3:    sel_a = {{(16 - XW){1'b0}}, axb};
            4'd4:    sel_a = {{(16 - XW){1'b0}}, ma0};
            4'd5:    sel_a = y2w[15:0];
            4'd6:    sel_a = y2w[31:16];
            4'd7:    sel_a = fbw[15:0];
            4'd8:    sel_a = fbw[31:16];
            4'd9:    sel_a = faw[15:0];
            4'd10:   sel_a = faw[31:16];
            default: sel_a = 16'd0;
        endcase
        case (c_b)
            5'd1:    sel_b = {{(15 - XW){1'b0}}, mn};
            5'd2:    sel_b = {{(16 - YW){1'b0}}, ay};
            5'd3:    sel_b = {{(15 - XW){1'b0}}, mb1};
            5'd4:    sel_b = {{(15 - XW){1'b0}}, ma1};
            5'd5:    sel_b = {{(14 - XW){1'b0}}, mb2};
            5'd6:    sel_b = {{(14 - XW){1'b0}}, ma2};
            5'd7:    sel_b = s1w[15:0];
            5'd8:    sel_b = s1w[31:16];
            5'd9:    sel_b = ynw[15:0];
            5'd10:   sel_b = ynw[31:16];
            5'd11:   sel_b = gbw[15:0];
            5'd12:   sel_b = gbw[31:16];
            5'd13:   sel_b = gaw[15:0];
            5'd14:   sel_b = gaw[31:16];
            5'd15:   sel_b = fbw[15:0];
            5'd16:   sel_b = fbw[31:16];
            5'd17:   sel_b = faw[15:0];
            5'd18:   sel_b = faw[31:16];
            default: sel_b = 16'd0;
        endcase
    end
    // a kept product lands two cycles on (mult16's registers)
    reg  [3:0]  t1, t2;
    always @(posedge clk) begin
        {t2, t1} <= {t1, (in_mom && mph == 3'd1 && c_kind == K_KEEP) ? c_dst : 4'd0};
        case (t2)
            R_S1: r_s1 <= px[2 * XW + 1:1];
            R_Y2: r_y2 <= px[2 * YW - 1:0];
            R_FB: r_fb <= px[2 * XW:1];
            R_FA: r_fa <= px[2 * XW:1];
            R_YN: r_yn <= px[XW + YW:0];
            R_GB: r_gb <= px[XW + YW + 1:0];
            R_GA: r_ga <= px[XW + YW + 1:0];
            default: ;
        endcase
    end
    // a moment's address and limbs
    function [RF_AW+2:0] moment(input [3:0] v);
        case (v)
            V_n:     moment = {V_N[RF_AW-1:0], V_N_LIMBS[2:0]};
            V_m10:   moment = {V_M10[RF_AW-1:0], V_M10_LIMBS[2:0]};
            V_m01:   moment = {V_M01[RF_AW-1:0], V_M01_LIMBS[2:0]};
            V_m20:   moment = {V_M20X6[RF_AW-1:0], V_M20X6_LIMBS[2:0]};
            V_m11:   moment = {V_M11[RF_AW-1:0], V_M11_LIMBS[2:0]};
            V_m02:   moment = {V_M02[RF_AW-1:0], V_M02_LIMBS[2:0]};
            V_m30:   moment = {V_M30[RF_AW-1:0], V_M30_LIMBS[2:0]};
            V_m21:   moment = {V_M21X6[RF_AW-1:0], V_M21X6_LIMBS[2:0]};
            V_m12:   moment = {V_M12[RF_AW-1:0], V_M12_LIMBS[2:0]};
            default: moment = {V_M03[RF_AW-1:0], V_M03_LIMBS[2:0]};
        endcase
    endfunction
    wire [RF_AW+2:0] c_mom = moment(c_dst);
    wire [31:0] c_reg = (c_dst == V_n) ? {{(31 - XW){1'b0}}, mn} : (c_dst == V_m10) ? s1w : ynw;

    // the operation a state issues (o_id follows the state every cycle; o_go says when)
    function [3:0] op_of(input [3:0] st_, input [2:0] step_);
        case (st_)
            W_INIT:  op_of = (step_ == 3'd0) ? OP_LOAD_Q : (step_ == 3'd1) ? OP_LOAD_R :
                             (step_ == 3'd2) ? OP_LOAD_CX2 : OP_LOAD_CY2;
            W_DDA:   op_of = (step_ == 3'd0) ? OP_R_RC : (step_ == 3'd2) ? OP_R_D : OP_Q_QC;
            W_ACC:   op_of = OP_NP + {1'b0, step_};
            W_MOM, W_BOX, W_RUN: op_of = OP_GEN;
            default: op_of = OP_OVERLAP;
        endcase
    endfunction
    task read_run(input [RW-1:0] addr);            // a scan from addr (nothing in flight)
        begin
            sa  <= addr;
            s_v <= 3'd0;
        end
    endtask
    // the run read, registered here once more (three cycles after the address): the bank multiplexer
    // behind the block RAMs gets a clock of its own
    reg  [YW+2*XW-1:0] rd_q;
    reg                other;                       // the run read belongs to another part
    always @(posedge clk) {rd_q, other} <= {rd_data, rd_root != part_root};

    // q (three limbs) held to [-1, 2^XW]
    reg  signed [CW-1:0] res_q;                    // the result as a q (three limbs), held to [-1, 2^XW]
    always @(posedge clk)
        res_q <= res[2][15] ? -1 : (res[2] != 16'd0 || res[1] != 16'd0 || res[0] > (16'd1 << XW)) ? (1 << XW) :
                 res[0][CW-1:0];
    always @(posedge clk) begin
        o_go <= 1'b0;
        o_id <= op_of(st, step);
        s_v  <= {s_v[1:0], scan};
        if (rst) begin
            st    <= W_IDLE;
            done  <= 1'b1;
            rp_on <= 1'b0;
        end else case (st)
            W_IDLE: if (start) begin
                done   <= 1'b0;
                ov     <= with_overlap;
                pa     <= first;                            // the part's first run ..
                a_lim  <= moments ? n_runs : p_end;           // .. to its last (after its moments pass)
                pb     <= {1'b0, p_end};
                pbm    <= p_end - 1'b1;
                b_v    <= 1'b0;
                cmp_n  <= 2'd0;
                d_init <= 1'b0;
                step   <= 3'd0;
                mo     <= moments;
                ru     <= run && !moments;
                g_set  <= run && !moments;           // a run pass writes its variables, the others add
                b_runs <= {RW{1'b0}};
                if (moments) begin
                    read_run(first);
                    rp_on <= 1'b0;
                end else if (run) read_run(rp_on ? rp : first);
                st     <= (moments || run) ? W_AREAD : W_INIT;
            end
            // the DDA's q and r of the first row, and the mirror centre: loads, one after the other
            W_INIT: if (can_issue) begin
                step <= step + 3'd1;
                case (step)
                    3'd0: o_go <= 1'b1;   // OP_LOAD_Q
                    3'd1: if (fin2) begin
                        qcl <= res_q;
                        o_go <= 1'b1;   // OP_LOAD_R
                    end else step <= step;
                    3'd2: if (fin) begin
                        rz <= res_z;
                        o_go <= 1'b1;   // OP_LOAD_CX2
                    end else step <= step;
                    3'd3: if (fin) begin
                        cx2 <= res[0][XW:0];
                        o_go <= 1'b1;   // OP_LOAD_CY2
                    end else step <= step;
                    default: if (fin) begin
                        cy2 <= res[0][YW:0];
                        read_run(pa);
                        st  <= W_AREAD;
                    end else step <= step;
                endcase
            end
            W_AREAD: if (s_v[2] && s_e[2]) begin
                step   <= 3'd0;
                st     <= mo ? W_BOX : ru ? W_RUN : W_FINISH;
                r_more <= 1'b0;
                if (ru) rp_on <= 1'b0;
            end else if (!s_v[2] || other) begin
                sa <= sa + 1'b1;
            end else begin
                {ay, axb, axa} <= rd_q;
                pa   <= s_a2 + 1'b1;
                if (mo) p_end <= s_a2 + 1'b1;
                step <= 3'd0;
                st   <= mo ? W_MOM : ru ? W_RUN : W_DDA;
                r_more <= 1'b1;
                if (ru) begin
                    rp    <= s_a2 + 1'b1;
                    rp_on <= 1'b1;
                end
                // the moments pass: the run's values and the box
                mn  <= {1'b0, rd_q[XW +: XW]} - {1'b0, rd_q[0 +: XW]} + 1'b1;
                mu  <= {1'b0, rd_q[XW +: XW]} + {1'b0, rd_q[0 +: XW]};
                mb1 <= {1'b0, rd_q[XW +: XW]} + 1'b1;
                mb2 <= {rd_q[XW +: XW], 1'b0} + 1'b1;
                ma0 <= (rd_q[0 +: XW] == {XW{1'b0}}) ? {XW{1'b0}} : rd_q[0 +: XW] - 1'b1;
                ma1 <= (rd_q[0 +: XW] == {XW{1'b0}}) ? {{XW{1'b0}}, 1'b1} : {1'b0, rd_q[0 +: XW]};
                ma2 <= (rd_q[0 +: XW] == {XW{1'b0}}) ? {{(XW + 1){1'b0}}, 1'b1} : {rd_q[0 +: XW], 1'b0} - 1'b1;
                me1 <= 6'd1;
                cur <= mom_step(6'd0);
                mph <= 3'd0;
                if (b_runs == {RW{1'b0}} || rd_q[0 +: XW] < bx_min) bx_min <= rd_q[0 +: XW];
                if (b_runs == {RW{1'b0}} || rd_q[XW +: XW] > bx_max) bx_max <= rd_q[XW +: XW];
                if (b_runs == {RW{1'b0}}) by_min <= rd_q[2 * XW +: YW];
                by_max <= rd_q[2 * XW +: YW];
                b_runs <= b_runs + 1'b1;
            end
            // the run's moments: the steps of mom_step
            W_MOM: case (mph)
                3'd0: case (c_kind)
                    K_END: begin
                        read_run(pa);
                        st <= W_AREAD;
                    end
                    K_REG: begin                     // the operands whether it issues or not: o_go
                        {g_x, g_n} <= c_mom;         // takes them only the cycle after
                        g_k   <= {32'd0, c_reg};
                        g_sub <= 1'b0;
                        if (can_issue) begin
                            o_go <= 1'b1;   // OP_GEN
                            me1  <= me1 + 1'b1;
                            cur  <= cur_next;
                        end
                    end
                    default: mph <= 3'd1;            // K_KEEP, K_TERM: the operands are registered
                endcase
                3'd1: if (c_kind == K_KEEP) begin    // issued: it lands in two cycles
                    me1 <= me1 + 1'b1;
                    cur <= cur_next;
                    mph <= 3'd0;
                end else mph <= 3'd2;                // K_TERM: issued
                3'd2: mph <= 3'd3;
                3'd3: begin
                    p_hold <= px;
                    mph    <= 3'd4;
                end
                default: begin
                    g_x   <= c_mom[RF_AW+2:3] + {{(RF_AW-2){1'b0}}, c_off};
                    g_n   <= c_mom[2:0] - {1'b0, c_off};
                    g_k   <= c_x2 ? {31'd0, p_hold, 1'b0} : {32'd0, p_hold};
                    g_sub <= c_sub;
                    if (can_issue && (!c_fence || quiet)) begin
                        o_go <= 1'b1;   // OP_GEN
                        me1  <= me1 + 1'b1;
                        cur  <= cur_next;
                        mph  <= 3'd0;
                    end
                end
            endcase
            // the part's box and run count, one operation each
            W_BOX: begin
                g_sub <= 1'b0;
                case (step)
                    3'd0: {g_x, g_n, g_k} <= {V_XMIN[RF_AW-1:0], V_XMIN_LIMBS[2:0], {{(64 - XW){1'b0}}, bx_min}};
                    3'd1: {g_x, g_n, g_k} <= {V_XMAX[RF_AW-1:0], V_XMAX_LIMBS[2:0], {{(64 - XW){1'b0}}, bx_max}};
                    3'd2: {g_x, g_n, g_k} <= {V_YMIN[RF_AW-1:0], V_YMIN_LIMBS[2:0], {{(64 - YW){1'b0}}, by_min}};
                    3'd3: {g_x, g_n, g_k} <= {V_YMAX[RF_AW-1:0], V_YMAX_LIMBS[2:0], {{(64 - YW){1'b0}}, by_max}};
                    default: {g_x, g_n, g_k} <= {V_N_RUNS[RF_AW-1:0], V_N_RUNS_LIMBS[2:0], {{(64 - RW){1'b0}}, b_runs}};
                endcase
                if (can_issue) begin
                    step <= step + 3'd1;
                    o_go <= step != 3'd5;   // OP_GEN
                    if (step == 3'd5) st <= W_FINISH;
                end
            end
            // take_run: run_more, then the run (when there is one), one operation each
            W_RUN: begin
                g_sub <= 1'b0;
                case (step)
                    3'd0: {g_x, g_n, g_k} <= {V_RUN_MORE[RF_AW-1:0], V_RUN_MORE_LIMBS[2:0], 63'd0, r_more};
                    3'd1: {g_x, g_n, g_k} <= {V_RUN_Y[RF_AW-1:0], V_RUN_Y_LIMBS[2:0], {{(64 - YW){1'b0}}, ay}};
                    3'd2: {g_x, g_n, g_k} <= {V_RUN_XA[RF_AW-1:0], V_RUN_XA_LIMBS[2:0], {{(64 - XW){1'b0}}, axa}};
                    default: {g_x, g_n, g_k} <= {V_RUN_XB[RF_AW-1:0], V_RUN_XB_LIMBS[2:0], {{(64 - XW){1'b0}}, axb}};
                endcase
                if (can_issue) begin
                    step <= step + 3'd1;
                    o_go <= step != 3'd4 && (r_more || step == 3'd0);   // OP_GEN
                    if (step == 3'd4) st <= W_FINISH;
                end
            end
            // a row on: r -= rc; if that borrowed: r += D (on r: after its write); q -= qc + borrow
            W_DDA: if (!d_init) begin
                d_init <= 1'b1;
                dy     <= ay;
                st     <= W_SPLIT;
            end else if (dy == ay && step == 3'd0) begin
                st <= W_SPLIT;
            end else case (step)
                3'd0: if (quiet) begin                                  // its fin is then the next one
                    o_go <= 1'b1;   // OP_R_RC
                    step <= 3'd1;
                end
                3'd1: if (fin) begin
                    borrow <= !res_c;
                    rz     <= res_z;
                    step   <= 3'd2;
                end
                3'd2: if (quiet) begin
                    if (borrow) o_go <= 1'b1;   // OP_R_D
                    step <= borrow ? 3'd3 : 3'd4;
                end
                3'd3: if (fin) begin
                    rz   <= res_z;
                    step <= 3'd4;
                end
                3'd4: if (can_issue) begin
                    o_go <= 1'b1;   // OP_Q_QC
                    step <= 3'd5;
                end
                default: if (fin2) begin
                    qcl  <= res_q;
                    dy   <= dy + 1'b1;
                    step <= 3'd0;
                end
            endcase
            // the bounds, then the two products (the multipliers' two registers)
            W_SPLIT: begin
                step <= step + 3'd1;
                case (step)
                    3'd0: begin
                        p_hi <= (sxb < qm) ? sxb : qm;
                        z    <= rz && (sxa <= qcl) && (qcl <= sxb);
                    end
                    3'd1: begin
                        n_p <= p_hi - sxa + 1;
                        m_s <= axa + p_hi[XW:0];
                    end
                    3'd2: begin
                        m_n  <= n_p[CW] ? {(XW + 1){1'b0}} : n_p[XW:0];
                        m_nz <= !n_p[CW] && n_p[XW:0] != {(XW + 1){1'b0}};
                    end
                    3'd3, 3'd4: ;
                    default: begin
                        step <= 3'd0;
                        st   <= W_ACC;
                    end
                endcase
            end
            // the sums, each on its own variable: one after the other without waiting
            W_ACC: if (can_issue) begin
                step <= step + 3'd1;
                case (step)
                    3'd0: if (m_nz) o_go <= 1'b1;   // OP_NP
                    3'd1: if (m_nz) o_go <= 1'b1;   // OP_XP2
                    3'd2: if (m_nz) o_go <= 1'b1;   // OP_YP
                    3'd3: if (z) o_go <= 1'b1;   // OP_NZ
                    3'd4: if (z) o_go <= 1'b1;   // OP_XZ
                    3'd5: if (z) o_go <= 1'b1;   // OP_YZ
                    default: begin
                        step <= 3'd0;
                        if (ov) st <= W_MERGE;
                        else begin
                            read_run(pa);
                            st <= W_AREAD;
                        end
                    end
                endcase
            end
            // merge: a B run ending before the A run leaves, adding their common part; one on the row
            // reaching past it adds its common part and stays for the next A run
            W_MERGE: if (!b_v && b_left) begin
                read_run(pbm);
                st <= W_BREAD;
            end else if (b_v && cmp_n != 2'd3) begin
                cmp_n <= cmp_n + 2'd1;                                  // the comparisons settle
            end else if (!b_v || !(b_before || b_same)) begin
                cmp_n <= 2'd0;
                read_run(pa);
                st <= W_AREAD;
            end else if (quiet) begin
                if (c_add) o_go <= 1'b1;   // OP_OVERLAP
                cmp_n <= 2'd0;
                if (b_before) b_v <= 1'b0;
                else begin
                    read_run(pa);
                    st <= W_AREAD;
                end
            end
            W_BREAD: if (!s_v[2] || other) begin       // the next B run (the part's first is its own)
                sa <= sa - 1'b1;
            end else begin
                by  <= $signed({1'b0, cy2}) - $signed({2'b00, rd_q[2*XW +: YW]});
                bxa <= $signed({1'b0, cx2}) - $signed({2'b00, rd_q[XW +: XW]});
                bxb <= $signed({1'b0, cx2}) - $signed({2'b00, rd_q[0 +: XW]});
                b_v <= 1'b1;
                pb  <= {1'b0, s_a2};
                pbm <= s_a2 - 1'b1;
                st  <= W_MERGE;
            end
            default: if (quiet) begin                                  // W_FINISH: the writes are done
                done <= 1'b1;
                st   <= W_IDLE;
            end
        endcase
    end
    wire unused = &{1'b0, p_hi[CW-1:XW+1]};
endmodule
`default_nettype wire
