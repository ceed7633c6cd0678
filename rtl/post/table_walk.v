`default_nettype none
// table_walk (SPEC 4.5): one pass over a frame's line table for the post-frame engine.
//
// Every pass splits the runs by one candidate line: side A reads the runs in stream order (rows
// ascending), a DDA follows q_y = floor(K_y / D), r_y from the first run's row (q0, r0) by
// K_y+1 = K_y - (qc D + rc), and each run [xa, xb] of row y adds
//     P (F > 0): [xa, min(xb, q - (r == 0))]        Q (F < 0): [max(xa, q + 1), xb]
// to the counts N, the doubled x sums X2 = sum (lo + hi)(hi - lo + 1) and the y sums of its side.
// A pass with the overlap also walks the table backwards (side B) and mirrors each run about the
// centre (cx2, cy2): rows and intervals of both sides then ascend together, and merging them like two
// sorted interval lists counts the part pixels whose mirror is a part pixel.
// One table read port (data two cycles after the address), one read in flight per side.
module table_walk (clk, rst, start, with_overlap, n_runs, cx2, cy2, d, rc, qc, q0, r0, rd_addr, rd_data, done,
                   overlap, np, xp2, yp, nq, xq2, yq);
    parameter MAX_W    = 2048;
    parameter MAX_H    = 2048;
    parameter MAX_RUNS = 4096;
`include "lirs_widths.vh"

    input  wire                    clk;
    input  wire                    rst;
    input  wire                    start;            // a pass; the parameters hold until done
    input  wire                    with_overlap;
    input  wire [RW-1:0]           n_runs;
    input  wire [XW:0]             cx2;
    input  wire [YW:0]             cy2;
    input  wire [D_W-1:0]          d;                // D = S N
    input  wire [D_W-1:0]          rc;               // 0 <= rc < D
    input  wire signed [LINE_W:0]  qc;               // C N = qc D + rc
    input  wire signed [Q_W-1:0]   q0;               // q0, r0 = divmod(K_y0, D)
    input  wire [D_W-1:0]          r0;
    output wire [RW-1:0]           rd_addr;
    input  wire [YW+2*XW-1:0]      rd_data;          // {y, xb, xa}
    output reg                     done;             // the pass is complete (and after a reset)
    output reg  [NW-1:0]           overlap;
    output reg  [NW-1:0]           np;
    output reg  [MW10:0]           xp2;
    output reg  [MW01-1:0]         yp;
    output reg  [NW-1:0]           nq;
    output reg  [MW10:0]           xq2;
    output reg  [MW01-1:0]         yq;

    lirs_check_params #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS)) u_check ();
    localparam CW = XW + 2;                            // signed x of a mirrored run: -(MAX_W-1) .. 2 MAX_W
    localparam YC = YW + 2;

    // ---------------------------------------------------------------- reads: A forwards, B backwards
    reg  [RW-1:0] pa;                                  // next run of side A
    reg  [RW:0]   pb;                                  // next run of side B + 1 (0: none left)
    reg           a_v, b_v, a_wait, b_wait, a_split;   // a run held / read in flight / split done
    reg  [1:0]    rd_pipe, rd_side;                    // reads in flight, their side (1 = B)
    reg           running, ov;
    wire          a_more = (pa != n_runs);
    wire          b_more = ov && (pb != {(RW + 1){1'b0}});
    wire          a_issue = running && !a_v && !a_wait && a_more;
    wire          b_issue = running && !b_v && !b_wait && b_more && !a_issue;
    assign rd_addr = a_issue ? pa : pb[RW-1:0] - 1'b1;
    wire [YW-1:0] r_y  = rd_data[2*XW +: YW];
    wire [XW-1:0] r_xb = rd_data[XW +: XW];
    wire [XW-1:0] r_xa = rd_data[0 +: XW];

    reg  [YW-1:0] ay;
    reg  [XW-1:0] axa, axb;
    reg  signed [YC-1:0] by;                           // side B mirrored: cy2 - y, [cx2 - xb, cx2 - xa]
    reg  signed [CW-1:0] bxa, bxb;

    // ---------------------------------------------------------------- DDA of the line
    reg  [YW-1:0]           dy;                        // the row q, r belong to
    reg                     d_init;                    // the first run's row is the DDA's row
    reg  signed [Q_W-1:0]   q;
    reg  [D_W-1:0]          r;
    wire signed [D_W+1:0]   r_sub = $signed({2'b00, r}) - $signed({2'b00, rc});
    wire signed [D_W+1:0]   r_add = r_sub + $signed({2'b00, d});      // in [0, D) when r_sub < 0
    wire                    borrow = r_sub[D_W+1];
    wire                    d_step = a_v && !a_split && d_init && (dy != ay);

    // ---------------------------------------------------------------- merge (the overlap)
    wire signed [YC-1:0] ays = $signed({2'b00, ay});
    wire signed [CW-1:0] axas = $signed({2'b00, axa});
    wire signed [CW-1:0] axbs = $signed({2'b00, axb});
    wire          b_gone = !b_v && !b_wait && !b_more;
    wire          merge = a_v && a_split && (b_v || b_gone);
    wire          same_row = b_v && (ays == by);
    wire          pop_a = merge && (b_gone || (ays < by) || (same_row && axbs < bxb));
    wire          pop_b = merge && b_v && !pop_a;
    wire signed [CW-1:0] lo_ab = (axas > bxa) ? axas : bxa;
    wire signed [CW-1:0] hi_ab = (axbs < bxb) ? axbs : bxb;
    wire signed [CW:0]   len_ab = hi_ab - lo_ab + 1;

    // ---------------------------------------------------------------- split of the held A run
    // q clamped into [-1, 2^XW] keeps the comparisons XW + 2 bits wide; the bounds do not change
    localparam signed [Q_W-1:0] Q_LO = -1;
    localparam signed [Q_W-1:0] Q_HI = {{(Q_W - XW - 1){1'b0}}, 1'b1, {XW{1'b0}}};
    wire signed [CW-1:0] qcl = (q < Q_LO) ? Q_LO[CW-1:0] : (q > Q_HI) ? Q_HI[CW-1:0] : q[CW-1:0];
    wire                 rz  = (r == {D_W{1'b0}});
    wire signed [CW-1:0] p_hi = (axbs < qcl - $signed({{(CW-1){1'b0}}, rz})) ? axbs : qcl - $signed({{(CW-1){1'b0}}, rz});
    wire signed [CW-1:0] q_lo = (axas > qcl + 1) ? axas : qcl + 1;
    wire signed [CW:0]   n_p = p_hi - axas + 1;
    wire signed [CW:0]   n_q = axbs - q_lo + 1;
    wire                 split = a_v && !a_split && (!d_init || dy == ay);
    // the two sides one cycle apart through the multipliers: (lo + hi) n and y n
    reg                  s_v;                          // side Q's cycle (side P's is the split's)
    reg  [XW:0]          sq_n, sq_s;                   // side Q's count and lo + hi, for its cycle
    reg  [YW-1:0]        s_y;
    wire [XW:0]          np_c = n_p[CW] ? {(XW + 1){1'b0}} : n_p[XW:0];
    wire [XW:0]          nq_c = n_q[CW] ? {(XW + 1){1'b0}} : n_q[XW:0];
    wire [XW:0]          m_n  = s_v ? sq_n : np_c;
    wire [XW:0]          m_s  = s_v ? sq_s : (axa + p_hi[XW:0]);
    wire                 m_v  = s_v || split;
    wire [31:0]          px, py;
    mult16 u_mx (.clk(clk), .a({{(15 - XW){1'b0}}, m_s}), .b({{(15 - XW){1'b0}}, m_n}), .p(px));
    mult16 u_my (.clk(clk), .a({{(16 - YW){1'b0}}, s_v ? s_y : ay}), .b({{(15 - XW){1'b0}}, m_n}), .p(py));
    reg  [1:0]           m_pv, m_pq;                   // the multipliers' two stages: valid, side Q
    reg  [XW:0]          m_n1, m_n2;

    always @(posedge clk) begin
        // reads come back two cycles after their address
        rd_pipe <= {rd_pipe[0], (a_issue || b_issue) && !rst && !start};
        rd_side <= {rd_side[0], b_issue};
        if (rst || start) begin
            running <= !rst;
            ov      <= with_overlap;
            pa      <= {RW{1'b0}};
            pb      <= {1'b0, n_runs};
            {a_v, b_v, a_wait, b_wait, a_split, d_init, s_v} <= 7'd0;
            q       <= q0;
            r       <= r0;
            overlap <= {NW{1'b0}};
            {np, nq} <= {2 * NW{1'b0}};
            {xp2, xq2} <= {2 * (MW10 + 1){1'b0}};
            {yp, yq} <= {2 * MW01{1'b0}};
            rd_pipe <= 2'b00;
            done    <= !start;
        end else begin
            if (a_issue) begin
                a_wait <= 1'b1;
                pa     <= pa + 1'b1;
            end
            if (b_issue) begin
                b_wait <= 1'b1;
                pb     <= pb - 1'b1;
            end
            if (rd_pipe[1] && !rd_side[1]) begin
                {ay, axb, axa} <= {r_y, r_xb, r_xa};
                a_v    <= 1'b1;
                a_wait <= 1'b0;
            end
            if (rd_pipe[1] && rd_side[1]) begin
                by     <= $signed({1'b0, cy2}) - $signed({2'b00, r_y});
                bxa    <= $signed({1'b0, cx2}) - $signed({2'b00, r_xb});
                bxb    <= $signed({1'b0, cx2}) - $signed({2'b00, r_xa});
                b_v    <= 1'b1;
                b_wait <= 1'b0;
            end
            if (d_step) begin
                dy <= dy + 1'b1;
                r  <= borrow ? r_add[D_W-1:0] : r_sub[D_W-1:0];
                q  <= q - {{(Q_W - LINE_W - 1){qc[LINE_W]}}, qc} - {{(Q_W - 1){1'b0}}, borrow};
            end
            if (split) begin
                a_split <= 1'b1;
                if (!d_init) begin
                    d_init <= 1'b1;
                    dy     <= ay;
                end
                sq_n <= nq_c;
                sq_s <= q_lo[XW:0] + axb;
                s_y  <= ay;
            end
            s_v <= split;
            if (pop_a) {a_v, a_split} <= 2'b00;
            if (pop_b) b_v <= 1'b0;
            if (merge && same_row && !len_ab[CW]) overlap <= overlap + {{(NW - XW - 1){1'b0}}, len_ab[XW:0]};
            m_pv <= {m_pv[0], m_v};
            m_pq <= {m_pq[0], s_v};
            m_n1 <= m_n;
            m_n2 <= m_n1;
            if (m_pv[1] && !m_pq[1]) begin
                np  <= np + {{(NW - XW - 1){1'b0}}, m_n2};
                xp2 <= xp2 + {{(MW10 - 2 * XW - 1){1'b0}}, px[2*XW+1:0]};
                yp  <= yp + {{(MW01 - XW - YW - 1){1'b0}}, py[XW+YW:0]};
            end
            if (m_pv[1] && m_pq[1]) begin
                nq  <= nq + {{(NW - XW - 1){1'b0}}, m_n2};
                xq2 <= xq2 + {{(MW10 - 2 * XW - 1){1'b0}}, px[2*XW+1:0]};
                yq  <= yq + {{(MW01 - XW - YW - 1){1'b0}}, py[XW+YW:0]};
            end
            // the pass ends once every A run is split, merged and summed
            if (running && !a_more && !a_v && !a_wait && !s_v && m_pv == 2'b00 && !m_v) begin
                running <= 1'b0;
                done    <= 1'b1;
            end
        end
    end
    wire unused = &{1'b0, len_ab[CW-1:XW+1], px[31:2*XW+2], py[31:XW+YW+1], r_add[D_W+1:D_W]};
endmodule
`default_nettype wire
