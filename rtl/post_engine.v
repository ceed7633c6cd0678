`default_nettype none
`include "lirs_layout.vh"
// The post-frame stage (SPEC 4): one descriptor at a time, from the accumulators and the line table
// to the 34-word record.
//
// Three threads share a normalize and a CORDIC:
//   main      central_moments (A - C, -2B, T) -> axis_angle -> line_setup (the CORDIC of line n + 1
//             beside the products of line n) -> table_walk with run_split -> choose -> direction,
//             on the MAC program u_mac (mac_seq);
//   c21       the threshold products, Re and -Im, the isotropy test and c21, on its own MAC program
//             u_mac2, from the accept on; it normalizes and rotates once the line setup has freed
//             the CORDIC (the main thread has priority on both units);
//   centroid  two divisions, beside central_moments.
// The line table bank is released when the walk ends. The record's head leaves as soon as the flags
// are known; its tail (direction, rotation, c21, overlap, areas) when the direction is done.
module post_engine (clk, rst, desc_valid, desc_ready, desc_frame_id, desc_flags, desc_width, desc_height,
                    desc_n_runs, desc_m00, desc_m10, desc_m01, desc_m20, desc_m11, desc_m02, desc_m30,
                    desc_m21, desc_m12, desc_m03, desc_xmin, desc_xmax, desc_ymin, desc_ymax, desc_alpha,
                    desc_iter_limit, desc_eq_thr, desc_cs_thr, desc_iso_thr, desc_min_area, desc_ref_angle,
                    rd_row_a, rowend_a, rd_run_a, run_a, rd_row_b, rowend_b, rd_run_b, run_b, rd_release,
                    m_axis_rec_tdata, m_axis_rec_tvalid, m_axis_rec_tready, m_axis_rec_tlast, busy);
    parameter MAX_W    = 2048;
    parameter MAX_H    = 2048;
    parameter MAX_RUNS = 4096;
    parameter N_LINES  = 2;

    function integer max2(input integer a, input integer b);
        max2 = (a > b) ? a : b;
    endfunction
    function [2:0] limbs(input integer w);                   // wide_mac operand limbs: 17 l + 1 >= w
        limbs = (w <= 18) ? 3'd1 : (w <= 35) ? 3'd2 : (w <= 52) ? 3'd3 : (w <= 69) ? 3'd4 :
                (w <= 86) ? 3'd5 : (w <= 103) ? 3'd6 : 3'd7;
    endfunction
    function [2:0] acc_limbs(input integer w);               // accumulator limbs: 17 l >= w, l >= 3
        acc_limbs = (w <= 51) ? 3'd3 : (w <= 68) ? 3'd4 : (w <= 85) ? 3'd5 : (w <= 102) ? 3'd6 : 3'd7;
    endfunction

    // SPEC section 2
    localparam XW     = $clog2(MAX_W);
    localparam YW     = $clog2(MAX_H);
    localparam RW     = $clog2(MAX_RUNS + 1);
    localparam NW     = XW + YW + 1;
    localparam MW10   = 2 * XW + YW + 1;
    localparam MW01   = XW + 2 * YW + 1;
    localparam MW20   = 3 * XW + YW + 1;
    localparam MW11   = 2 * XW + 2 * YW + 1;
    localparam MW02   = XW + 3 * YW + 1;
    localparam MW30   = 4 * XW + YW + 1;
    localparam MW21   = 3 * XW + 2 * YW + 1;
    localparam MW12   = 2 * XW + 3 * YW + 1;
    localparam MW03   = XW + 4 * YW + 1;
    localparam MW1    = max2(MW10, MW01);
    localparam MW2    = max2(MW20, max2(MW11, MW02));
    localparam MW3    = max2(max2(MW30, MW21), max2(MW12, MW03));
    localparam M2_W   = NW + MW2 + 2;
    localparam M3_W   = 2 * NW + MW3 + 5;
    localparam D_W    = NW + 19;
    localparam CN_W   = NW + 20;
    localparam K_W    = 21 + max2(NW + YW, MW10);
    localparam DIR_W  = NW + MW1 + 2;
    localparam CENT_W = max2(XW, YW) + 16;
    localparam UW     = NW + YW + 1;
    // products of this schedule (signed widths)
    localparam E_W    = max2(NW + MW3 + 1, MW1 + MW2 + 2) + 3;   // N (m30 + m12) - m10 (3 m20 + m02) - 2 m01 m11
    localparam S2_W   = 2 * MW1 + 2;                             // m10^2 + m01^2
    localparam Y0_W   = max2(MW01, NW + YW) + 2;                 // m01 - N c
    localparam NY_W   = NW + YW + 1;                             // N ymin, N ymax
    localparam THR_W  = NW + 18;                                 // N * threshold
    // main MAC: A - C, -2B, T, Y0, N ymin/ymax, line setup, direction
    localparam AW1    = 17 * limbs(max2(max2(MW2 + 2, MW11 + 2), max2(Y0_W, max2(NY_W, UW)))) + 1;
    localparam BW1    = 17 * limbs(max2(MW01 + 2, max2(20, NW + 1))) + 1;
    localparam LACC1  = acc_limbs(max2(M2_W, max2(K_W, max2(DIR_W, CN_W))));
    localparam ACW1   = 17 * LACC1;
    // c21 MAC: thresholds, E1, E2, s2, Re, -Im, isotropy
    localparam AW2    = 17 * limbs(max2(max2(E_W, S2_W + 1), max2(MW3 + 2, 33))) + 1;
    localparam BW2    = 17 * limbs(max2(MW1 + 1, max2(NW + 1, 18))) + 1;
    localparam LACC2  = acc_limbs(M3_W);
    localparam ACW2   = 17 * LACC2;

    input  wire              clk;
    input  wire              rst;
    input  wire              desc_valid;
    output wire              desc_ready;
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
    input  wire [23:0]       desc_alpha;
    input  wire [7:0]        desc_iter_limit;
    input  wire [16:0]       desc_eq_thr;
    input  wire [16:0]       desc_cs_thr;
    input  wire [16:0]       desc_iso_thr;
    input  wire [31:0]       desc_min_area;
    input  wire [23:0]       desc_ref_angle;
    output wire [YW-1:0]     rd_row_a;
    input  wire [RW-1:0]     rowend_a;
    output wire [RW-1:0]     rd_run_a;
    input  wire [2*XW-1:0]   run_a;
    output wire [YW-1:0]     rd_row_b;
    input  wire [RW-1:0]     rowend_b;
    output wire [RW-1:0]     rd_run_b;
    input  wire [2*XW-1:0]   run_b;
    output reg               rd_release;
    output wire [31:0]       m_axis_rec_tdata;
    output wire              m_axis_rec_tvalid;
    input  wire              m_axis_rec_tready;
    output wire              m_axis_rec_tlast;
    output wire              busy;

    generate
        if (MAX_W < 16 || MAX_W > 4096) begin : bad_MAX_W
            invalid_parameter_MAX_W u();
        end
        if (MAX_H < 16 || MAX_H > 4096) begin : bad_MAX_H
            invalid_parameter_MAX_H u();
        end
        if (MAX_RUNS < 2 || MAX_RUNS > 65535) begin : bad_MAX_RUNS
            invalid_parameter_MAX_RUNS u();
        end
        if (N_LINES < 1 || N_LINES > 8) begin : bad_N_LINES
            invalid_parameter_N_LINES u();
        end
        if (ACW2 < AW2) begin : bad_mac_widths               // E1, E2, s2 are operands of Re, -Im
            invalid_mac_widths u();
        end
    endgenerate

    // ---------------------------------------------------------------- the frame's descriptor
    reg [15:0]     fid, sflags, wid, hgt;
    reg [RW-1:0]   nruns;
    reg [NW-1:0]   n;
    reg [MW10-1:0] m10;
    reg [MW01-1:0] m01;
    reg [MW20-1:0] m20;
    reg [MW11-1:0] m11;
    reg [MW02-1:0] m02;
    reg [MW30-1:0] m30;
    reg [MW21-1:0] m21;
    reg [MW12-1:0] m12;
    reg [MW03-1:0] m03;
    reg [XW-1:0]   xmin, xmax;
    reg [YW-1:0]   ymin, ymax;
    reg [23:0]     alpha, refang;
    reg [16:0]     eq_thr, cs_thr, iso_thr;
    reg [31:0]     min_area;
    // sums feeding the products (SPEC 4.1, regrouped), registered at the accept
    reg signed [MW2:0]   d2002;                   // m20 - m02
    reg        [MW2:0]   p2002;                   // m20 + m02
    reg        [MW3:0]   p3012, p2103;            // m30 + m12, m21 + m03
    reg        [MW2+1:0] p3202, p2032;            // 3 m20 + m02, m20 + 3 m02

    localparam [4:0] S_IDLE = 5'd0, S_START = 5'd1, S_AXIS_W = 5'd2, S_NORMA_W = 5'd3, S_CORDA_W = 5'd4,
                     S_LSTART = 5'd5, S_LROT_W = 5'd6, S_LMAC_W = 5'd7, S_WALK_GO = 5'd8, S_WALK_W = 5'd9,
                     S_CHOOSE = 5'd10, S_HEAD = 5'd11, S_DIR_W = 5'd12, S_NORMD_W = 5'd13, S_CORDD_Q = 5'd14,
                     S_CORDD_W = 5'd15, S_FINAL = 5'd16, S_PACKW = 5'd17;
    reg [4:0] state;
    wire      accept = (state == S_IDLE) && desc_valid;
    assign desc_ready = (state == S_IDLE);

    reg         empty;                            // N = 0
    reg  [3:0]  lines;                            // min(max(ITER_LIMIT, 1), N_LINES)
    wire        full      = sflags[`LIRS_FLAG_TABLE_FULL];
    wire [7:0]  lines_req = (desc_iter_limit == 8'd0) ? 8'd1 : desc_iter_limit;
    localparam [31:0] NL  = N_LINES;

    // ---------------------------------------------------------------- centroid (SPEC 4.2)
    reg  [2:0]              cst;                  // 0 idle, 1 xc, 2 yc, 3-5 derived rows, 6 done
    reg                     cdiv_go;
    reg  [CENT_W-1:0]       xc, yc;
    reg  [XW:0]             cx2;
    reg  [YW:0]             cy2;
    reg  [YW-1:0]           c_row, b_row;         // first rows of walk sides A and B
    reg  [YW:0]             a_rows, b_rows;
    wire                    cdiv_done, cdiv_busy;
    wire signed [CENT_W:0]  cdiv_q;
    wire [NW:0]             cdiv_r;
    // numerator of the next division (m10 at the start, m01 once xc is done), registered with cdiv_go
    // so that its adder is not in front of the divider's own start logic
    wire [MW1:0]            cnum_m = (cst == 3'd1) ? {{(MW1 + 1 - MW01){1'b0}}, m01} : {{(MW1 + 1 - MW10){1'b0}}, m10};
    reg  [MW1+18:0]         cdiv_num;
    always @(posedge clk) cdiv_num <= {1'b0, cnum_m, 17'd0} + {{(MW1 + 19 - NW){1'b0}}, n};
    divider #(.NUM_W(MW1 + 19), .DEN_W(NW + 1), .QUO_W(CENT_W)) u_cdiv (
        .clk(clk), .rst(rst), .start(cdiv_go), .num(cdiv_num), .den({n, 1'b0}),
        .done(cdiv_done), .busy(cdiv_busy), .quo(cdiv_q), .rem(cdiv_r));
    wire [CENT_W:0]   xr     = {1'b0, xc} + {{(CENT_W - 14){1'b0}}, 15'd16384};
    wire [CENT_W:0]   yr     = {1'b0, yc} + {{(CENT_W - 14){1'b0}}, 15'd16384};
    wire [YW+1:0]     b_left = {2'b00, ymax} - {2'b00, b_row} + 1'b1;
    wire              cent_done = (cst == 3'd6);

    // ---------------------------------------------------------------- shared normalize and CORDIC
    reg                     norm_go, norm_c;      // norm_c, cor_c21: the c21 thread's run
    reg                     cor_go, cor_c21, cor_mode;
    reg                     norm_d2;              // main: normalize [R0, R1, 0]
    reg  signed [ACW1-1:0]  r0, r1, r2;
    reg  signed [ACW2-1:0]  x1, x2, x3;           // c21 thread: E1/Re, E2/-Im, s2
    reg  signed [29:0]      cv0, cv1;             // c21 thread: normalized [Re, -Im]
    wire                    norm_done;
    wire signed [29:0]      no0, no1, no2;
    wire signed [ACW2-1:0]  r0x = {{(ACW2 - ACW1){r0[ACW1-1]}}, r0};
    wire signed [ACW2-1:0]  r1x = {{(ACW2 - ACW1){r1[ACW1-1]}}, r1};
    wire signed [ACW2-1:0]  r2x = norm_d2 ? {ACW2{1'b0}} : {{(ACW2 - ACW1){r2[ACW1-1]}}, r2};
    normalize #(.W(ACW2)) u_norm (
        .clk(clk), .rst(rst), .start(norm_go), .v0(norm_c ? x1 : r0x), .v1(norm_c ? x2 : r1x),
        .v2(norm_c ? {ACW2{1'b0}} : r2x), .done(norm_done), .o0(no0), .o1(no1), .o2(no2));
    reg                     norm_busy;
    always @(posedge clk)
        if (rst) norm_busy <= 1'b0;
        else if (norm_go) norm_busy <= 1'b1;
        else if (norm_done) norm_busy <= 1'b0;

    reg  [23:0]             phi;
    wire                    cor_done, cor_busy;
    wire [27:0]             cor_z;
    wire signed [31:0]      cor_mag;
    wire signed [19:0]      cor_c, cor_s;
    wire signed [29:0]      cx_in = cor_c21 ? cv0 : no0;
    wire signed [29:0]      cy_in = cor_c21 ? cv1 : no1;
    cordic u_cordic (
        .clk(clk), .rst(rst), .start(cor_go), .mode(cor_mode),
        .x_in({{2{cx_in[29]}}, cx_in}), .y_in({{2{cy_in[29]}}, cy_in}), .z_in({phi, 4'd0}),
        .done(cor_done), .busy(cor_busy), .z_out(cor_z), .mag(cor_mag), .c_out(cor_c), .s_out(cor_s));
    reg                     cor_own;              // a run is in flight
    always @(posedge clk)
        if (rst) cor_own <= 1'b0;
        else if (cor_go) cor_own <= 1'b1;
        else if (cor_done) cor_own <= 1'b0;
    wire        cor_idle = !cor_own && !cor_go;
    wire        norm_idle = !norm_busy && !norm_go;
    wire [27:0] z_round  = cor_z + 28'd8;
    wire [27:0] z2_round = cor_z + 28'd16;
    wire [23:0] z_angle  = z_round[27:4];         // z_to_angle
    wire [22:0] z_axis   = z2_round[27:5];        // z_to_axis

    // ---------------------------------------------------------------- main MAC program
    localparam [3:0] A_M10 = 4'd0, A_M01 = 4'd1, A_N = 4'd2, A_D2002 = 4'd3, A_P2002 = 4'd4, A_2M11 = 4'd5,
                     A_Y0 = 4'd6, A_NYMIN = 4'd7, A_NYMAX = 4'd8, A_UA = 4'd9, A_UB = 4'd10, A_YZ = 4'd11,
                     A_XW = 4'd12;
    localparam [3:0] B_N = 4'd0, B_M10 = 4'd1, B_M01 = 4'd2, B_2M01 = 4'd3, B_ROW = 4'd4, B_ONE = 4'd5,
                     B_YMIN = 4'd6, B_YMAX = 4'd7, B_S = 4'd8, B_C = 4'd9, B_NW = 4'd10, B_GA = 4'd11,
                     B_GB = 4'd12, B_NSQ = 4'd13;
    localparam [3:0] T_R0 = 4'd0, T_R1 = 4'd1, T_R2 = 4'd2, T_Y0 = 4'd3, T_NYMIN = 4'd4, T_NYMAX = 4'd5,
                     T_LD = 4'd6, T_LCN = 4'd7, T_LK = 4'd8;
    localparam [4:0] P_AXIS = 5'd0, P_AXIS_E = 5'd7, P_Y0 = 5'd8, P_Y0_E = 5'd11, P_LINE = 5'd12,
                     P_LINE_E = 5'd15, P_DIR = 5'd16, P_DIR_E = 5'd23;
    localparam [2:0] L_M2 = acc_limbs(M2_W), L_Y0 = acc_limbs(Y0_W), L_NY = acc_limbs(NY_W),
                     L_D = acc_limbs(D_W + 1), L_CN = acc_limbs(CN_W), L_K = acc_limbs(K_W),
                     L_DIR = acc_limbs(DIR_W);

    wire [4:0] pc;
    reg        mac_go;                            // start the program mac_pf .. mac_pl
    reg  [4:0] mac_pf, mac_pl;
    reg  [3:0] op_a, op_b, op_tag;
    reg  [2:0] op_lacc;
    reg        op_neg, op_negq, op_first, op_last;
    always @* begin
        {op_neg, op_negq, op_first, op_last} = 4'b0000;
        op_tag = T_R0;
        case (pc)
            // A - C = N (m20 - m02) - m10^2 + m01^2;  -2B = m10 (2 m01) - (2 m11) N;  T = N (m20 + m02) - m10^2 - m01^2
            5'd0:  begin op_a = A_D2002; op_b = B_N;    op_lacc = L_M2; op_first = 1'b1; end
            5'd1:  begin op_a = A_M10;   op_b = B_M10;  op_lacc = L_M2; op_neg = 1'b1; end
            5'd2:  begin op_a = A_M01;   op_b = B_M01;  op_lacc = L_M2; op_last = 1'b1; op_tag = T_R0; end
            5'd3:  begin op_a = A_M10;   op_b = B_2M01; op_lacc = L_M2; op_first = 1'b1; end
            5'd4:  begin op_a = A_2M11;  op_b = B_N;    op_lacc = L_M2; op_neg = 1'b1; op_last = 1'b1; op_tag = T_R1; end
            5'd5:  begin op_a = A_P2002; op_b = B_N;    op_lacc = L_M2; op_first = 1'b1; end
            5'd6:  begin op_a = A_M10;   op_b = B_M10;  op_lacc = L_M2; op_neg = 1'b1; end
            5'd7:  begin op_a = A_M01;   op_b = B_M01;  op_lacc = L_M2; op_neg = 1'b1; op_last = 1'b1; op_tag = T_R2; end
            // Y0 = m01 - N c (then K_c = S m10 + C Y0); N ymin, N ymax (for Y over the chosen side)
            5'd8:  begin op_a = A_M01;   op_b = B_ONE;  op_lacc = L_Y0; op_first = 1'b1; end
            5'd9:  begin op_a = A_N;     op_b = B_ROW;  op_lacc = L_Y0; op_neg = 1'b1; op_last = 1'b1; op_tag = T_Y0; end
            5'd10: begin op_a = A_N;     op_b = B_YMIN; op_lacc = L_NY; op_first = 1'b1; op_last = 1'b1; op_tag = T_NYMIN; end
            5'd11: begin op_a = A_N;     op_b = B_YMAX; op_lacc = L_NY; op_first = 1'b1; op_last = 1'b1; op_tag = T_NYMAX; end
            // line ln: D = N S, CN = N C, K_c = m10 S + Y0 C
            5'd12: begin op_a = A_N;     op_b = B_S;    op_lacc = L_D;  op_first = 1'b1; op_last = 1'b1; op_tag = T_LD; end
            5'd13: begin op_a = A_N;     op_b = B_C;    op_lacc = L_CN; op_first = 1'b1; op_last = 1'b1; op_tag = T_LCN; end
            5'd14: begin op_a = A_M10;   op_b = B_S;    op_lacc = L_K;  op_first = 1'b1; end
            5'd15: begin op_a = A_Y0;    op_b = B_C;    op_lacc = L_K;  op_last = 1'b1; op_tag = T_LK; end
            // direction (SPEC 4.6) with W = P, or P and the on-line pixels when the smaller side is Q,
            // and s = -1 for Q: dx = s (N X_W - m10 N_W), dy = s (m01 N_W - N Y_W),
            // N Y_W = (N ymin) G_A + (N ymax) G_B + N U_A + N U_B + N [Q] Y_Z
            5'd16: begin op_a = A_XW;    op_b = B_N;    op_lacc = L_DIR; op_negq = 1'b1; op_first = 1'b1; end
            5'd17: begin op_a = A_M10;   op_b = B_NW;   op_lacc = L_DIR; op_negq = 1'b1; op_neg = 1'b1; op_last = 1'b1; op_tag = T_R0; end
            5'd18: begin op_a = A_M01;   op_b = B_NW;   op_lacc = L_DIR; op_negq = 1'b1; op_first = 1'b1; end
            5'd19: begin op_a = A_NYMIN; op_b = B_GA;   op_lacc = L_DIR; op_negq = 1'b1; op_neg = 1'b1; end
            5'd20: begin op_a = A_NYMAX; op_b = B_GB;   op_lacc = L_DIR; op_negq = 1'b1; op_neg = 1'b1; end
            5'd21: begin op_a = A_UA;    op_b = B_N;    op_lacc = L_DIR; op_negq = 1'b1; op_neg = 1'b1; end
            5'd22: begin op_a = A_UB;    op_b = B_N;    op_lacc = L_DIR; op_negq = 1'b1; op_neg = 1'b1; end
            default: begin op_a = A_YZ;  op_b = B_NSQ;  op_lacc = L_DIR; op_negq = 1'b1; op_neg = 1'b1; op_last = 1'b1; op_tag = T_R1; end
        endcase
    end

    reg  signed [Y0_W-1:0]  y0;
    reg         [NY_W-2:0]  nymin, nymax;
    reg  signed [19:0]      lc, ls;               // line direction (C, S), S >= 1
    reg         [D_W-1:0]   ld;
    reg  signed [CN_W-1:0]  lcn;
    reg  signed [K_W-1:0]   lk;
    reg         [NW-1:0]    ch_ga, ch_gb, nw_s;   // the chosen line's side counts, N_W
    reg  signed [UW-1:0]    ch_ua, ch_ub;
    reg         [MW01-1:0]  ch_yz;
    reg         [MW10-1:0]  xw_s;                 // X_W
    reg                     sq;                   // the smaller side is Q
    reg  signed [AW1-1:0]   a_val;
    reg  signed [BW1-1:0]   b_val;
    reg         [2:0]       op_la, op_lb;
    always @* begin
        case (op_a)
            A_M10:   begin a_val = {{(AW1 - MW10){1'b0}}, m10};        op_la = limbs(MW10 + 1); end
            A_M01:   begin a_val = {{(AW1 - MW01){1'b0}}, m01};        op_la = limbs(MW01 + 1); end
            A_N:     begin a_val = {{(AW1 - NW){1'b0}}, n};            op_la = limbs(NW + 1); end
            A_D2002: begin a_val = {{(AW1 - MW2 - 1){d2002[MW2]}}, d2002}; op_la = limbs(MW2 + 1); end
            A_P2002: begin a_val = {{(AW1 - MW2 - 1){1'b0}}, p2002};   op_la = limbs(MW2 + 2); end
            A_2M11:  begin a_val = {{(AW1 - MW11 - 1){1'b0}}, m11, 1'b0}; op_la = limbs(MW11 + 2); end
            A_Y0:    begin a_val = {{(AW1 - Y0_W){y0[Y0_W-1]}}, y0};   op_la = limbs(Y0_W); end
            A_NYMIN: begin a_val = {{(AW1 - NY_W + 1){1'b0}}, nymin};  op_la = limbs(NY_W); end
            A_NYMAX: begin a_val = {{(AW1 - NY_W + 1){1'b0}}, nymax};  op_la = limbs(NY_W); end
            A_UA:    begin a_val = {{(AW1 - UW){ch_ua[UW-1]}}, ch_ua}; op_la = limbs(UW); end
            A_UB:    begin a_val = {{(AW1 - UW){ch_ub[UW-1]}}, ch_ub}; op_la = limbs(UW); end
            A_YZ:    begin a_val = {{(AW1 - MW01){1'b0}}, ch_yz};      op_la = limbs(MW01 + 1); end
            default: begin a_val = {{(AW1 - MW10){1'b0}}, xw_s};       op_la = limbs(MW10 + 1); end
        endcase
        case (op_b)
            B_N:     begin b_val = {{(BW1 - NW){1'b0}}, n};            op_lb = limbs(NW + 1); end
            B_M10:   begin b_val = {{(BW1 - MW10){1'b0}}, m10};        op_lb = limbs(MW10 + 1); end
            B_M01:   begin b_val = {{(BW1 - MW01){1'b0}}, m01};        op_lb = limbs(MW01 + 1); end
            B_2M01:  begin b_val = {{(BW1 - MW01 - 1){1'b0}}, m01, 1'b0}; op_lb = limbs(MW01 + 2); end
            B_ROW:   begin b_val = {{(BW1 - YW){1'b0}}, c_row};        op_lb = limbs(YW + 1); end
            B_ONE:   begin b_val = 1;                                  op_lb = 3'd1; end
            B_YMIN:  begin b_val = {{(BW1 - YW){1'b0}}, ymin};         op_lb = limbs(YW + 1); end
            B_YMAX:  begin b_val = {{(BW1 - YW){1'b0}}, ymax};         op_lb = limbs(YW + 1); end
            B_S:     begin b_val = {{(BW1 - 20){ls[19]}}, ls};         op_lb = limbs(20); end
            B_C:     begin b_val = {{(BW1 - 20){lc[19]}}, lc};         op_lb = limbs(20); end
            B_NW:    begin b_val = {{(BW1 - NW){1'b0}}, nw_s};         op_lb = limbs(NW + 1); end
            B_GA:    begin b_val = {{(BW1 - NW){1'b0}}, ch_ga};        op_lb = limbs(NW + 1); end
            B_GB:    begin b_val = {{(BW1 - NW){1'b0}}, ch_gb};        op_lb = limbs(NW + 1); end
            default: begin b_val = {{(BW1 - NW){1'b0}}, sq ? n : {NW{1'b0}}}; op_lb = limbs(NW + 1); end
        endcase
    end

    wire              mac_res_v, mac_done, mac_free;
    wire [ACW1-1:0]   mac_res;
    wire [3:0]        mac_tag;
    mac_seq #(.PCW(5), .LA((AW1 - 1) / 17), .LB((BW1 - 1) / 17), .LACC(LACC1), .TAGW(4)) u_mac (
        .clk(clk), .rst(rst), .go(mac_go), .pc_first(mac_pf), .pc_last(mac_pl), .pc(pc), .op_a(a_val),
        .op_b(b_val), .op_la(op_la), .op_lb(op_lb), .op_lacc(op_lacc), .op_neg(op_neg ^ (op_negq & sq)),
        .op_first(op_first), .op_last(op_last), .op_tag(op_tag), .res_valid(mac_res_v), .res(mac_res),
        .res_tag(mac_tag), .done(mac_done), .free(mac_free));

    // ---------------------------------------------------------------- c21 MAC program
    localparam [3:0] U_N = 4'd0, U_M10 = 4'd1, U_M01 = 4'd2, U_P3012 = 4'd3, U_P2103 = 4'd4, U_P3202 = 4'd5,
                     U_P2032 = 4'd6, U_2M11 = 4'd7, U_X1 = 4'd8, U_X2 = 4'd9, U_2X3 = 4'd10, U_TN = 4'd11,
                     U_ISO16 = 4'd12;
    localparam [2:0] V_N = 3'd0, V_M10 = 3'd1, V_M01 = 3'd2, V_EQ = 3'd3, V_CS = 3'd4, V_KQ = 3'd5, V_ISO = 3'd6;
    localparam [2:0] Q_X1 = 3'd0, Q_X2 = 3'd1, Q_X3 = 3'd2, Q_EQN = 3'd3, Q_CSN = 3'd4, Q_ISO = 3'd5;
    localparam [3:0] R_A = 4'd0, R_A_E = 4'd9, R_B = 4'd10, R_B_E = 4'd13, R_ISO1 = 4'd14, R_ISO2 = 4'd15;
    localparam [2:0] L_THR = acc_limbs(THR_W), L_E = acc_limbs(E_W), L_S2 = acc_limbs(S2_W),
                     L_RE = acc_limbs(M3_W), L_ISO = acc_limbs(48);

    wire [3:0] pc2;
    reg        mac2_go;                           // start the program mac2_pf .. mac2_pl
    reg  [3:0] mac2_pf, mac2_pl;
    reg  [3:0] op2_a;
    reg  [2:0] op2_b, op2_tag, op2_lacc;
    reg        op2_neg, op2_first, op2_last;
    always @* begin
        {op2_neg, op2_first, op2_last} = 3'b000;
        op2_tag = Q_X1;
        case (pc2)
            // N EQ_THR, N CS_THR; E1 = N (m30 + m12) - m10 (3 m20 + m02) - m01 (2 m11);
            // E2 = N (m21 + m03) - m01 (m20 + 3 m02) - m10 (2 m11); s2 = m10^2 + m01^2
            4'd0:  begin op2_a = U_N;     op2_b = V_EQ;  op2_lacc = L_THR; op2_first = 1'b1; op2_last = 1'b1; op2_tag = Q_EQN; end
            4'd1:  begin op2_a = U_N;     op2_b = V_CS;  op2_lacc = L_THR; op2_first = 1'b1; op2_last = 1'b1; op2_tag = Q_CSN; end
            4'd2:  begin op2_a = U_P3012; op2_b = V_N;   op2_lacc = L_E;  op2_first = 1'b1; end
            4'd3:  begin op2_a = U_P3202; op2_b = V_M10; op2_lacc = L_E;  op2_neg = 1'b1; end
            4'd4:  begin op2_a = U_2M11;  op2_b = V_M01; op2_lacc = L_E;  op2_neg = 1'b1; op2_last = 1'b1; op2_tag = Q_X1; end
            4'd5:  begin op2_a = U_P2103; op2_b = V_N;   op2_lacc = L_E;  op2_first = 1'b1; end
            4'd6:  begin op2_a = U_P2032; op2_b = V_M01; op2_lacc = L_E;  op2_neg = 1'b1; end
            4'd7:  begin op2_a = U_2M11;  op2_b = V_M10; op2_lacc = L_E;  op2_neg = 1'b1; op2_last = 1'b1; op2_tag = Q_X2; end
            4'd8:  begin op2_a = U_M10;   op2_b = V_M10; op2_lacc = L_S2; op2_first = 1'b1; end
            4'd9:  begin op2_a = U_M01;   op2_b = V_M01; op2_lacc = L_S2; op2_last = 1'b1; op2_tag = Q_X3; end
            // Re = N E1 + m10 2 s2 (SPEC 4.1: N^2 (m30 + m12) - N (...) + 2 m10 s2), -Im = -N E2 - m01 2 s2
            4'd10: begin op2_a = U_X1;    op2_b = V_N;   op2_lacc = L_RE; op2_first = 1'b1; end
            4'd11: begin op2_a = U_2X3;   op2_b = V_M10; op2_lacc = L_RE; op2_last = 1'b1; op2_tag = Q_X1; end
            4'd12: begin op2_a = U_X2;    op2_b = V_N;   op2_lacc = L_RE; op2_neg = 1'b1; op2_first = 1'b1; end
            4'd13: begin op2_a = U_2X3;   op2_b = V_M01; op2_lacc = L_RE; op2_neg = 1'b1; op2_last = 1'b1; op2_tag = Q_X2; end
            // isotropy (SPEC 4.3): ISO_THR ((t KQ) >> 16)
            4'd14: begin op2_a = U_TN;    op2_b = V_KQ;  op2_lacc = L_ISO; op2_first = 1'b1; op2_last = 1'b1; op2_tag = Q_ISO; end
            default: begin op2_a = U_ISO16; op2_b = V_ISO; op2_lacc = L_ISO; op2_first = 1'b1; op2_last = 1'b1; op2_tag = Q_ISO; end
        endcase
    end

    reg  signed [29:0]      tn;                   // normalized T
    reg         [47:0]      iso_p;                // t KQ, then ISO_THR ((t KQ) >> 16)
    reg         [THR_W-1:0] eqn, csn;             // EQ_THR N, CS_THR N
    reg  signed [AW2-1:0]   a2_val;
    reg  signed [BW2-1:0]   b2_val;
    reg         [2:0]       op2_la, op2_lb;
    always @* begin
        case (op2_a)
            U_N:     begin a2_val = {{(AW2 - NW){1'b0}}, n};            op2_la = limbs(NW + 1); end
            U_M10:   begin a2_val = {{(AW2 - MW10){1'b0}}, m10};        op2_la = limbs(MW10 + 1); end
            U_M01:   begin a2_val = {{(AW2 - MW01){1'b0}}, m01};        op2_la = limbs(MW01 + 1); end
            U_P3012: begin a2_val = {{(AW2 - MW3 - 1){1'b0}}, p3012};   op2_la = limbs(MW3 + 2); end
            U_P2103: begin a2_val = {{(AW2 - MW3 - 1){1'b0}}, p2103};   op2_la = limbs(MW3 + 2); end
            U_P3202: begin a2_val = {{(AW2 - MW2 - 2){1'b0}}, p3202};   op2_la = limbs(MW2 + 3); end
            U_P2032: begin a2_val = {{(AW2 - MW2 - 2){1'b0}}, p2032};   op2_la = limbs(MW2 + 3); end
            U_2M11:  begin a2_val = {{(AW2 - MW11 - 1){1'b0}}, m11, 1'b0}; op2_la = limbs(MW11 + 2); end
            U_X1:    begin a2_val = x1[AW2-1:0];                        op2_la = limbs(E_W); end
            U_X2:    begin a2_val = x2[AW2-1:0];                        op2_la = limbs(E_W); end
            U_2X3:   begin a2_val = {x3[AW2-2:0], 1'b0};                op2_la = limbs(S2_W + 1); end
            U_TN:    begin a2_val = {{(AW2 - 30){tn[29]}}, tn};         op2_la = limbs(31); end
            default: begin a2_val = {{(AW2 - 32){1'b0}}, iso_p[47:16]}; op2_la = limbs(33); end
        endcase
        case (op2_b)
            V_N:     begin b2_val = {{(BW2 - NW){1'b0}}, n};            op2_lb = limbs(NW + 1); end
            V_M10:   begin b2_val = {{(BW2 - MW10){1'b0}}, m10};        op2_lb = limbs(MW10 + 1); end
            V_M01:   begin b2_val = {{(BW2 - MW01){1'b0}}, m01};        op2_lb = limbs(MW01 + 1); end
            V_EQ:    begin b2_val = {{(BW2 - 17){1'b0}}, eq_thr};       op2_lb = limbs(18); end
            V_CS:    begin b2_val = {{(BW2 - 17){1'b0}}, cs_thr};       op2_lb = limbs(18); end
            V_KQ:    begin b2_val = 107922;                             op2_lb = limbs(18); end
            default: begin b2_val = {{(BW2 - 17){1'b0}}, iso_thr};      op2_lb = limbs(18); end
        endcase
    end

    wire              mac2_res_v, mac2_done, mac2_free;
    wire [ACW2-1:0]   mac2_res;
    wire [2:0]        mac2_tag;
    mac_seq #(.PCW(4), .LA((AW2 - 1) / 17), .LB((BW2 - 1) / 17), .LACC(LACC2), .TAGW(3)) u_mac2 (
        .clk(clk), .rst(rst), .go(mac2_go), .pc_first(mac2_pf), .pc_last(mac2_pl), .pc(pc2), .op_a(a2_val),
        .op_b(b2_val), .op_la(op2_la), .op_lb(op2_lb), .op_lacc(op2_lacc), .op_neg(op2_neg),
        .op_first(op2_first), .op_last(op2_last), .op_tag(op2_tag), .res_valid(mac2_res_v), .res(mac2_res),
        .res_tag(mac2_tag), .done(mac2_done), .free(mac2_free));

    // ---------------------------------------------------------------- table walk and run_split
    reg                 walk_go, walked;
    wire                walk_done;
    wire [NW-1:0]       walk_ov;
    wire [1:0]          f_valid, f_step;
    wire [2*XW-1:0]     f_xa, f_xb;
    wire [2*YW-1:0]     f_y;
    table_walk #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS)) u_walk (
        .clk(clk), .rst(rst), .start(walk_go), .a_row(c_row), .a_rows(a_rows), .b_row(b_row),
        .b_rows(b_rows), .self_pair(!cy2[0]), .cx2(cx2),
        .rd_row_a(rd_row_a), .rowend_a(rowend_a), .rd_run_a(rd_run_a), .run_a(run_a),
        .rd_row_b(rd_row_b), .rowend_b(rowend_b), .rd_run_b(rd_run_b), .run_b(run_b),
        .f_valid(f_valid), .f_xa(f_xa), .f_xb(f_xb), .f_y(f_y), .f_step(f_step),
        .done(walk_done), .overlap(walk_ov));

    reg  [3:0]          ln;                       // line being set up, then the line being chosen
    reg                 ln_more;                  // ln + 1 < lines, set with ln (out of the start logic)
    wire [N_LINES-1:0]  rs_ready, rs_idle;
    wire [NW-1:0]       rs_ga [0:N_LINES-1];
    wire [NW-1:0]       rs_gb [0:N_LINES-1];
    wire [UW-1:0]       rs_ua [0:N_LINES-1];
    wire [UW-1:0]       rs_ub [0:N_LINES-1];
    wire [MW10-1:0]     rs_xp [0:N_LINES-1];
    wire [NW-1:0]       rs_nz [0:N_LINES-1];
    wire [MW10-1:0]     rs_xz [0:N_LINES-1];
    wire [MW01-1:0]     rs_yz [0:N_LINES-1];
    reg  [N_LINES-1:0]  rs_load;                  // run_split ln takes D, CN, K
    genvar gi;
    generate
        for (gi = 0; gi < N_LINES; gi = gi + 1) begin : ls_
            wire [2*NW-1:0] g;
            wire [2*UW-1:0] u;
            run_split #(.MAX_W(MAX_W), .MAX_H(MAX_H)) u_split (
                .clk(clk), .rst(rst), .load(rs_load[gi]), .ld_d(ld), .ld_cn(lcn), .ld_k(lk),
                .ld_boff(cy2[0]), .ready(rs_ready[gi]), .f_valid(f_valid), .f_xa(f_xa), .f_xb(f_xb),
                .f_y(f_y), .f_step(f_step), .g(g), .u(u), .xp(rs_xp[gi]), .nz(rs_nz[gi]),
                .xz(rs_xz[gi]), .yz(rs_yz[gi]), .idle(rs_idle[gi]));
            assign rs_ga[gi] = g[NW-1:0];
            assign rs_gb[gi] = g[2*NW-1:NW];
            assign rs_ua[gi] = u[UW-1:0];
            assign rs_ub[gi] = u[2*UW-1:UW];
        end
    endgenerate
    wire [N_LINES-1:0] used_lines = ~({N_LINES{1'b1}} << lines);

    // choose_line (SPEC 4.6), candidate ln in six steps cs: select, N_P, N_Q and N_P - N_Q, |.|, compare,
    // decide
    reg  [2:0]      cs;
    reg  [NW-1:0]   s_ga, s_gb, s_nz, c_np, c_nzn, c_nq, c_ad;
    reg  [UW-1:0]   s_ua, s_ub;
    reg  [MW10-1:0] s_xp, s_xz;
    reg  [MW01-1:0] s_yz;
    reg  [NW+1:0]   c_df;
    reg             c_ne, c_sq, c_ok;
    integer q;
    always @(posedge clk) begin
        for (q = 0; q < N_LINES; q = q + 1)
            if ({28'd0, ln} == q)
                {s_ga, s_gb, s_nz, s_ua, s_ub, s_xp, s_xz, s_yz} <= {rs_ga[q], rs_gb[q], rs_nz[q], rs_ua[q],
                                                                     rs_ub[q], rs_xp[q], rs_xz[q], rs_yz[q]};
        c_np  <= s_ga + s_gb;
        c_nzn <= n - s_nz;
        c_nq  <= c_nzn - c_np;
        c_df  <= {1'b0, c_np, 1'b0} - {2'b00, c_nzn};                 // N_P - N_Q
        c_ad  <= c_df[NW+1] ? -c_df[NW-1:0] : c_df[NW-1:0];
        c_ne  <= (c_np != {NW{1'b0}}) && (c_nq != {NW{1'b0}});
        c_sq  <= !c_df[NW+1] && (c_df != {(NW + 2){1'b0}});           // N_Q < N_P
        c_ok  <= c_ne && ({2'b00, c_ad, 16'd0} > eqn);
    end

    // ---------------------------------------------------------------- record fields
    reg  [22:0]        axis;
    reg  [23:0]        c21, ldir, direction, rotation;
    reg  signed [31:0] mag;
    reg                iso_f, iso_done, c21_done, lines_done, tail_ok, centro, thr_done;
    reg  [NW-1:0]      overlap, area_s, area_l;
    reg  [3:0]         n_used;
    reg  [15:0]        flags;
    wire               use_dir = walked && !centro && (n_used != 4'd0);
    wire [23:0]        rot_dir = ldir - refang;
    wire [22:0]        rot_axis = axis - refang[22:0];
    wire               border = !empty && (xmin == {XW{1'b0}} || ymin == {YW{1'b0}} ||
                                           {{(16 - XW){1'b0}}, xmax} == wid - 16'd1 ||
                                           {{(16 - YW){1'b0}}, ymax} == hgt - 16'd1);
    wire [15:0]        post_flags = ({15'd0, empty} << `LIRS_FLAG_EMPTY)
                                  | ({15'd0, {{(32 - NW){1'b0}}, n} < min_area} << `LIRS_FLAG_TOO_SMALL)
                                  | ({15'd0, border} << `LIRS_FLAG_BORDER)
                                  | ({15'd0, centro} << `LIRS_FLAG_CENTROSYMMETRIC)
                                  | ({15'd0, iso_f} << `LIRS_FLAG_ISOTROPIC)
                                  | ({15'd0, walked && !centro && n_used == 4'd0} << `LIRS_FLAG_NO_SPLIT);
    wire               rp_ready, rp_writing, rp_busy;
    wire               rp_start = (state == S_HEAD) && iso_done && (empty || cent_done) && rp_ready;
    reg                rp_go;

    // ---------------------------------------------------------------- main thread
    reg  y0_l;                                     // Y0, N ymin, N ymax issued
    wire y0_go   = cent_done && !y0_l && mac_free;
    wire m_norm  = (state == S_AXIS_W || state == S_DIR_W) && mac_done && norm_idle;   // main starts normalize
    wire m_cor   = (state == S_NORMA_W && norm_done) || state == S_LSTART ||
                   (state == S_LROT_W && cor_idle && y0_l && mac_done && ln_more) ||
                   (state == S_CORDD_Q && cor_idle);

    integer j;
    task launch(input [4:0] first, input [4:0] last);
        begin
            mac_go <= 1'b1;
            mac_pf <= first;
            mac_pl <= last;
        end
    endtask
    task first_line;                              // ln = 0: the line setup and the choice start here
        begin
            ln      <= 4'd0;
            ln_more <= (lines > 4'd1);
        end
    endtask
    task next_line;
        begin
            ln      <= ln + 4'd1;
            ln_more <= (ln + 4'd2 < lines);
        end
    endtask

    always @(posedge clk) begin
        cdiv_go    <= 1'b0;
        walk_go    <= 1'b0;
        rd_release <= 1'b0;
        rs_load    <= {N_LINES{1'b0}};
        rp_go      <= rp_start && !rst;
        mac_go     <= 1'b0;
        if (mac_res_v)
            case (mac_tag)
                T_R0:    r0 <= mac_res;
                T_R1:    r1 <= mac_res;
                T_R2:    r2 <= mac_res;
                T_Y0:    y0 <= mac_res[Y0_W-1:0];
                T_NYMIN: nymin <= mac_res[NY_W-2:0];
                T_NYMAX: nymax <= mac_res[NY_W-2:0];
                T_LD:    ld <= mac_res[D_W-1:0];
                T_LCN:   lcn <= mac_res[CN_W-1:0];
                default: lk <= mac_res[K_W-1:0];
            endcase
        case (cst)                                 // centroid thread
            3'd1, 3'd2: if (cdiv_done) begin
                if (cst == 3'd1) xc <= cdiv_q[CENT_W-1:0];
                else yc <= cdiv_q[CENT_W-1:0];
                cdiv_go <= (cst == 3'd1);
                cst     <= cst + 3'd1;
            end
            3'd3: begin
                cx2 <= xr[XW+15:15];                // round(2 xc): the doubled symmetry centre
                cy2 <= yr[YW+15:15];
                cst <= 3'd4;
            end
            3'd4: begin
                c_row <= cy2[YW:1];
                b_row <= cy2[YW:1] + {{(YW - 1){1'b0}}, cy2[0]};
                cst   <= 3'd5;
            end
            3'd5: begin
                a_rows <= {1'b0, c_row} - {1'b0, ymin} + 1'b1;
                b_rows <= b_left[YW+1] ? {(YW + 1){1'b0}} : b_left[YW:0];
                cst    <= 3'd6;
            end
            default: ;
        endcase
        if (y0_go && (state == S_NORMA_W || state == S_CORDA_W || state == S_LSTART || state == S_LROT_W)) begin
            launch(P_Y0, P_Y0_E);
            y0_l <= 1'b1;
        end

        case (state)
            S_IDLE: if (accept) begin
                fid <= desc_frame_id;  sflags <= desc_flags;  wid <= desc_width;  hgt <= desc_height;
                nruns <= desc_n_runs;  n <= desc_m00;  m10 <= desc_m10;  m01 <= desc_m01;
                m20 <= desc_m20;  m11 <= desc_m11;  m02 <= desc_m02;  m30 <= desc_m30;  m21 <= desc_m21;
                m12 <= desc_m12;  m03 <= desc_m03;
                xmin <= desc_xmin;  xmax <= desc_xmax;  ymin <= desc_ymin;  ymax <= desc_ymax;
                alpha <= desc_alpha;  eq_thr <= desc_eq_thr;
                empty <= (desc_m00 == {NW{1'b0}});
                lines <= (lines_req > NL[7:0]) ? NL[3:0] : lines_req[3:0];
                cs_thr <= desc_cs_thr;  iso_thr <= desc_iso_thr;  min_area <= desc_min_area;
                refang <= desc_ref_angle;
                d2002 <= {{(MW2 + 1 - MW20){1'b0}}, desc_m20} - {{(MW2 + 1 - MW02){1'b0}}, desc_m02};
                p2002 <= {{(MW2 + 1 - MW20){1'b0}}, desc_m20} + {{(MW2 + 1 - MW02){1'b0}}, desc_m02};
                p3012 <= {{(MW3 + 1 - MW30){1'b0}}, desc_m30} + {{(MW3 + 1 - MW12){1'b0}}, desc_m12};
                p2103 <= {{(MW3 + 1 - MW21){1'b0}}, desc_m21} + {{(MW3 + 1 - MW03){1'b0}}, desc_m03};
                xc <= {CENT_W{1'b0}};  yc <= {CENT_W{1'b0}};  axis <= 23'd0;
                overlap <= {NW{1'b0}};  area_s <= {NW{1'b0}};  area_l <= {NW{1'b0}};  n_used <= 4'd0;
                walked <= 1'b0;  centro <= 1'b0;  y0_l <= 1'b0;  lines_done <= 1'b0;  tail_ok <= 1'b0;
                cst <= 3'd0;
                state <= S_START;
            end
            S_START: begin
                // 2 m20 + (m20 + m02), one adder a cycle after the accept (first used at c21 op 3)
                p3202 <= {{(MW2 + 1 - MW20){1'b0}}, m20, 1'b0} + {1'b0, p2002};
                p2032 <= {{(MW2 + 1 - MW02){1'b0}}, m02, 1'b0} + {1'b0, p2002};
                if (empty) begin
                    rd_release <= 1'b1;
                    state      <= S_HEAD;
                end else begin
                    cst     <= 3'd1;
                    cdiv_go <= 1'b1;
                    launch(P_AXIS, P_AXIS_E);
                    state   <= S_AXIS_W;
                end
            end
            S_AXIS_W: if (m_norm) state <= S_NORMA_W;               // normalize([A - C, -2B, T])
            S_NORMA_W: if (norm_done) begin
                tn    <= no2;
                state <= S_CORDA_W;
            end
            S_CORDA_W: if (cor_done) begin
                axis <= z_axis;
                mag  <= cor_mag;
                if (full) begin                                    // no walk: the axis is the answer
                    lines_done <= 1'b1;
                    rd_release <= 1'b1;
                    state      <= S_HEAD;
                end else begin
                    state <= S_LSTART;
                end
            end
            S_LSTART: begin                                        // line_setup: phi_1 = axis + ALPHA
                phi   <= {1'b0, axis} + alpha;
                first_line;
                state <= S_LROT_W;
            end
            S_LROT_W: if (cor_idle && y0_l && mac_done) begin
                lc <= cor_s[19] ? -cor_c : cor_c;                  // the same line with S >= 0
                ls <= cor_s[19] ? -cor_s : (cor_s == 20'sd0) ? 20'sd1 : cor_s;
                if (ln_more) phi <= phi + alpha;                    // rotate the next line meanwhile
                else lines_done <= 1'b1;
                launch(P_LINE, P_LINE_E);
                state <= S_LMAC_W;
            end
            S_LMAC_W: if (mac_done) begin
                for (j = 0; j < N_LINES; j = j + 1) rs_load[j] <= ({28'd0, ln} == j);
                next_line;
                state   <= ln_more ? S_LROT_W : S_WALK_GO;
            end
            S_WALK_GO: if (rs_load == {N_LINES{1'b0}} && (rs_ready & used_lines) == used_lines) begin
                walk_go <= 1'b1;
                walked  <= 1'b1;
                state   <= S_WALK_W;
            end
            S_WALK_W: if (!walk_go && walk_done && (&rs_idle) && thr_done) begin   // walk_go: done is the last walk's
                rd_release <= 1'b1;
                overlap    <= walk_ov;
                centro     <= ({2'b00, walk_ov, 16'd0} >= csn);
                first_line;
                cs         <= 3'd0;
                state      <= S_CHOOSE;
            end
            S_CHOOSE: if (cs != 3'd5) begin
                cs <= cs + 3'd1;
            end else if (c_ok) begin                               // n_used = ln + 1
                n_used <= ln + 4'd1;
                sq     <= c_sq;
                area_s <= c_sq ? c_nq : c_np;
                area_l <= c_sq ? c_np : c_nq;
                ch_ga  <= s_ga;
                ch_gb  <= s_gb;
                ch_ua  <= s_ua;
                ch_ub  <= s_ub;
                ch_yz  <= s_yz;
                nw_s   <= c_np + (c_sq ? s_nz : {NW{1'b0}});
                xw_s   <= s_xp + (c_sq ? s_xz : {MW10{1'b0}});
                state  <= S_HEAD;
            end else if (ln_more) begin
                next_line;
                cs <= 3'd0;
            end else begin
                state <= S_HEAD;
            end
            S_HEAD: if (rp_start) begin                            // the flags are known: the record starts
                flags <= sflags | post_flags;
                if (use_dir) begin
                    launch(P_DIR, P_DIR_E);
                    state <= S_DIR_W;
                end else begin
                    state <= S_FINAL;
                end
            end
            S_DIR_W: if (m_norm) state <= S_NORMD_W;                // normalize([dx, dy])
            S_NORMD_W: if (norm_done) state <= S_CORDD_Q;
            S_CORDD_Q: if (cor_idle) state <= S_CORDD_W;
            S_CORDD_W: if (cor_done) begin
                ldir  <= z_angle;
                state <= S_FINAL;
            end
            S_FINAL: begin
                direction <= empty ? 24'd0 : use_dir ? ldir : {1'b0, axis};
                rotation  <= empty ? 24'd0 : use_dir ? rot_dir : {1'b0, rot_axis};
                tail_ok   <= 1'b1;
                state     <= S_PACKW;
            end
            default: if (c21_done && !rp_writing) state <= S_IDLE;
        endcase
        if (rst) begin                  // the pulses too: a reset must not release a bank or start a unit
            state      <= S_IDLE;
            mac_go     <= 1'b0;
            cst        <= 3'd0;
            cdiv_go    <= 1'b0;
            walk_go    <= 1'b0;
            rd_release <= 1'b0;
            rs_load    <= {N_LINES{1'b0}};
        end
    end

    // ---------------------------------------------------------------- c21 thread
    localparam [3:0] C_IDLE = 4'd0, C_A = 4'd1, C_B = 4'd2, C_ISO1 = 4'd3, C_ISO2 = 4'd4, C_NORM = 4'd5,
                     C_NORM_W = 4'd6, C_COR = 4'd7, C_COR_W = 4'd8;
    reg  [3:0] cth;
    // the units are taken only after the line setup, and never between the main thread's normalize and
    // CORDIC of the direction (its normalized values wait in the normalize outputs)
    wire c_norm = (cth == C_NORM) && lines_done && norm_idle && !m_norm && state != S_NORMD_W && state != S_CORDD_Q;
    wire c_cor  = (cth == C_COR) && cor_idle && !m_cor;

    task launch2(input [3:0] first, input [3:0] last);
        begin
            mac2_go <= 1'b1;
            mac2_pf <= first;
            mac2_pl <= last;
        end
    endtask

    always @(posedge clk) begin
        mac2_go <= 1'b0;
        if (mac2_res_v)
            case (mac2_tag)
                Q_X1:    x1 <= mac2_res;
                Q_X2:    x2 <= mac2_res;
                Q_X3:    x3 <= mac2_res;
                Q_EQN:   eqn <= mac2_res[THR_W-1:0];
                Q_CSN:   csn <= mac2_res[THR_W-1:0];
                default: iso_p <= mac2_res[47:0];
            endcase
        case (cth)
            C_IDLE: if (state == S_START) begin
                iso_f    <= 1'b0;
                iso_done <= empty;
                c21_done <= empty;
                thr_done <= 1'b0;
                if (!empty) begin
                    launch2(R_A, R_A_E);
                    cth <= C_A;
                end
            end
            C_A: if (mac2_done) begin                             // N EQ_THR, N CS_THR are known
                thr_done <= 1'b1;
                launch2(R_B, R_B_E);
                cth <= C_B;
            end
            C_B: if (mac2_done && state > S_NORMA_W) begin       // t of the axis normalize is known
                launch2(R_ISO1, R_ISO1);
                cth <= C_ISO1;
            end
            C_ISO1: if (mac2_done) begin
                launch2(R_ISO2, R_ISO2);
                cth <= C_ISO2;
            end
            C_ISO2: if (mac2_done && state > S_CORDA_W) begin    // and the magnitude
                iso_f    <= {mag, 16'd0} <= iso_p;
                iso_done <= 1'b1;
                cth      <= C_NORM;
            end
            C_NORM: if (c_norm) cth <= C_NORM_W;
            C_NORM_W: if (norm_done) begin
                cv0 <= no0;
                cv1 <= no1;
                cth <= C_COR;
            end
            C_COR: if (c_cor) cth <= C_COR_W;
            default: if (cor_done) begin
                c21      <= z_angle;
                c21_done <= 1'b1;
                cth      <= C_IDLE;
            end
        endcase
        if (rst) begin
            cth     <= C_IDLE;
            mac2_go <= 1'b0;
        end
    end

    // normalize and CORDIC starts (main first)
    always @(posedge clk) begin
        norm_go <= m_norm || c_norm;
        if (m_norm) begin
            norm_c  <= 1'b0;
            norm_d2 <= (state == S_DIR_W);
        end else if (c_norm) begin
            norm_c <= 1'b1;
        end
        cor_go <= m_cor || c_cor;
        if (m_cor) begin
            cor_c21  <= 1'b0;
            cor_mode <= (state == S_LSTART || state == S_LROT_W);
        end else if (c_cor) begin
            cor_c21  <= 1'b1;
            cor_mode <= 1'b0;
        end
        if (rst) begin
            norm_go <= 1'b0;
            cor_go  <= 1'b0;
        end
    end

    // ---------------------------------------------------------------- result_pack (SPEC 6.2)
    reg  [32*`LIRS_RECORD_WORDS-1:0] rec;
    always @* begin
        rec = {(32 * `LIRS_RECORD_WORDS){1'b0}};
        rec[32 * `LIRS_FIELD_FLAGS_WORD + `LIRS_FIELD_FLAGS_LSB +: 16]       = flags;
        rec[32 * `LIRS_FIELD_FRAME_ID_WORD + `LIRS_FIELD_FRAME_ID_LSB +: 16] = fid;
        rec[32 * `LIRS_FIELD_WIDTH_WORD + `LIRS_FIELD_WIDTH_LSB +: 16]       = wid;
        rec[32 * `LIRS_FIELD_HEIGHT_WORD + `LIRS_FIELD_HEIGHT_LSB +: 16]     = hgt;
        rec[32 * `LIRS_FIELD_N_USED_WORD + `LIRS_FIELD_N_USED_LSB +: 4]      = n_used;
        rec[32 * `LIRS_FIELD_N_RUNS_WORD + `LIRS_FIELD_N_RUNS_LSB +: RW]     = nruns;
        rec[32 * `LIRS_FIELD_M00_WORD + `LIRS_FIELD_M00_LSB +: NW]           = n;
        rec[32 * `LIRS_FIELD_M10_WORD + `LIRS_FIELD_M10_LSB +: MW10]         = m10;
        rec[32 * `LIRS_FIELD_M01_WORD + `LIRS_FIELD_M01_LSB +: MW01]         = m01;
        rec[32 * `LIRS_FIELD_M20_WORD + `LIRS_FIELD_M20_LSB +: MW20]         = m20;
        rec[32 * `LIRS_FIELD_M11_WORD + `LIRS_FIELD_M11_LSB +: MW11]         = m11;
        rec[32 * `LIRS_FIELD_M02_WORD + `LIRS_FIELD_M02_LSB +: MW02]         = m02;
        rec[32 * `LIRS_FIELD_M30_WORD + `LIRS_FIELD_M30_LSB +: MW30]         = m30;
        rec[32 * `LIRS_FIELD_M21_WORD + `LIRS_FIELD_M21_LSB +: MW21]         = m21;
        rec[32 * `LIRS_FIELD_M12_WORD + `LIRS_FIELD_M12_LSB +: MW12]         = m12;
        rec[32 * `LIRS_FIELD_M03_WORD + `LIRS_FIELD_M03_LSB +: MW03]         = m03;
        rec[32 * `LIRS_FIELD_XMIN_WORD + `LIRS_FIELD_XMIN_LSB +: XW]         = xmin;
        rec[32 * `LIRS_FIELD_XMAX_WORD + `LIRS_FIELD_XMAX_LSB +: XW]         = xmax;
        rec[32 * `LIRS_FIELD_YMIN_WORD + `LIRS_FIELD_YMIN_LSB +: YW]         = ymin;
        rec[32 * `LIRS_FIELD_YMAX_WORD + `LIRS_FIELD_YMAX_LSB +: YW]         = ymax;
        rec[32 * `LIRS_FIELD_XC_WORD + `LIRS_FIELD_XC_LSB +: CENT_W]         = xc;
        rec[32 * `LIRS_FIELD_YC_WORD + `LIRS_FIELD_YC_LSB +: CENT_W]         = yc;
        rec[32 * `LIRS_FIELD_AXIS_WORD + `LIRS_FIELD_AXIS_LSB +: 23]         = axis;
        rec[32 * `LIRS_FIELD_DIRECTION_WORD + `LIRS_FIELD_DIRECTION_LSB +: 24] = direction;
        rec[32 * `LIRS_FIELD_ROTATION_WORD + `LIRS_FIELD_ROTATION_LSB +: 24] = rotation;
        rec[32 * `LIRS_FIELD_C21_WORD + `LIRS_FIELD_C21_LSB +: 24]           = empty ? 24'd0 : c21;
        rec[32 * `LIRS_FIELD_OVERLAP_WORD + `LIRS_FIELD_OVERLAP_LSB +: NW]   = overlap;
        rec[32 * `LIRS_FIELD_AREA_SMALL_WORD + `LIRS_FIELD_AREA_SMALL_LSB +: NW] = area_s;
        rec[32 * `LIRS_FIELD_AREA_LARGE_WORD + `LIRS_FIELD_AREA_LARGE_LSB +: NW] = area_l;
    end

    result_pack u_pack (
        .clk(clk), .rst(rst), .start(rp_go), .rec(rec), .tail_ok(tail_ok && c21_done), .ready(rp_ready),
        .writing(rp_writing), .busy(rp_busy), .m_axis_tdata(m_axis_rec_tdata), .m_axis_tvalid(m_axis_rec_tvalid),
        .m_axis_tready(m_axis_rec_tready), .m_axis_tlast(m_axis_rec_tlast));

    assign busy = (state != S_IDLE) || rp_busy;
    wire unused = &{1'b0, mac2_free, cdiv_busy, cor_busy, cdiv_r, cdiv_q[CENT_W], xr[CENT_W:XW+16], xr[14:0], yr[CENT_W:YW+16],
                    yr[14:0], z_round[3:0], z2_round[4:0], x3[ACW2-1:AW2-1], no2[0]};
endmodule
`default_nettype wire
