`default_nettype none
// table_walk (SPEC 4.5): one pass over the line table by row pairs (y, cy2 - y), outward from the
// centre, computing the centrosymmetry overlap and feeding every stored run once to the run_split units.
//
// Side A (read port A) walks rows c, c-1, .. ymin with each row's runs in ascending x; side B (port B)
// walks rows c + b_off, .., ymax in descending x, so that the mirrored runs [cx2 - xb, cx2 - xa] come
// in ascending order. Row k of both sides forms pair k. Per side, a bound reader streams rowend[] into
// a queue (row r spans rowend[r-1] .. rowend[r] - 1), and a run reader issues one run read per cycle
// (an empty row costs one cycle) into a second queue; the split feed (f_*) is the read data. Read data
// follows its address by two cycles and comes from the block RAM's output register, so it feeds the
// queues and the split directly.
// The merge pops the queue heads of one pair like a two-list interval intersection and adds every
// common pixel twice (once for each of the two mirror pixels), or once in the centre row when cy2 is
// even (pair 0 is row c with itself; its side B copy is not fed to the split).
module table_walk (clk, rst, start, a_row, a_rows, b_row, b_rows, self_pair, cx2, rd_row_a, rowend_a,
                   rd_run_a, run_a, rd_row_b, rowend_b, rd_run_b, run_b, f_valid, f_xa, f_xb, f_y, f_step,
                   done, overlap);
    parameter MAX_W    = 2048;
    parameter MAX_H    = 2048;
    parameter MAX_RUNS = 4096;
    localparam XW = $clog2(MAX_W);
    localparam YW = $clog2(MAX_H);
    localparam RW = $clog2(MAX_RUNS + 1);
    localparam NW = XW + YW + 1;
    localparam CW = XW + 2;                            // signed x, mirrored x in [-(MAX_W-1), 2 MAX_W]
    localparam EW = YW + 2 + 2 * CW;                   // queue entry: {last of its row, pair, lo, hi} (> RW bits)

    input  wire              clk;
    input  wire              rst;
    input  wire              start;
    input  wire [YW-1:0]     a_row;                    // c: first row of side A
    input  wire [YW:0]       a_rows;                   // c - ymin + 1
    input  wire [YW-1:0]     b_row;                    // c + b_off: first row of side B
    input  wire [YW:0]       b_rows;                   // ymax - b_row + 1 (0: none)
    input  wire              self_pair;                // b_off = 0
    input  wire [XW:0]       cx2;
    output wire [YW-1:0]     rd_row_a;
    input  wire [RW-1:0]     rowend_a;
    output wire [RW-1:0]     rd_run_a;
    input  wire [2*XW-1:0]   run_a;
    output wire [YW-1:0]     rd_row_b;
    input  wire [RW-1:0]     rowend_b;
    output wire [RW-1:0]     rd_run_b;
    input  wire [2*XW-1:0]   run_b;
    output wire [1:0]        f_valid;
    output wire [2*XW-1:0]   f_xa;
    output wire [2*XW-1:0]   f_xb;
    output wire [2*YW-1:0]   f_y;
    output wire [1:0]        f_step;
    output reg               done;
    output reg  [NW-1:0]     overlap;

    wire [RW-1:0]   rowend [0:1];
    wire [2*XW-1:0] run    [0:1];
    assign rowend[0] = rowend_a;
    assign rowend[1] = rowend_b;
    assign run[0]    = run_a;
    assign run[1]    = run_b;
    wire [1:0]    pop_run;                              // merge pops the head of side s
    wire [1:0]    exhausted;                            // side s has nothing left to deliver
    reg  [YW:0]   kc, kc1;                              // the pair being merged, and kc + 1
    wire          kc_adv;                               // kc moves on after this cycle

    genvar s, f;
    generate
        for (s = 0; s < 2; s = s + 1) begin : sd
            // queue 0: row bounds, queue 1: runs {last, pair, lo, hi}; 8 entries, then a head register
            wire [1:0]    push, pop;
            wire [EW-1:0] din [0:1];
            wire [EW-1:0] head [0:1];
            wire [3:0]    cnt [0:1];                      // entries, head included
            wire [1:0]    hval;                           // the head is valid
            wire [EW-1:0] peek [0:1];                     // the entry after the head
            wire [1:0]    refl;
            for (f = 0; f < 2; f = f + 1) begin : q
                // pk is mem[rp] (whenever that entry has been written), from registers so that the merge
                // compares registers rather than distributed-RAM reads: pk0 and pk1 hold the entries at
                // rp and rp + 1 after this cycle's write, and the refill of the last cycle picks one
                reg [EW-1:0] mem [0:7];
                reg [EW-1:0] hd, pk0, pk1;
                reg [2:0]    wp, rp, rp1;                 // rp1 = rp + 1
                reg [3:0]    n;                           // entries in mem
                reg          hv, rf;
                wire         refill = (!hv || pop[f]) && (n != 4'd0);
                wire [EW-1:0] pk    = rf ? pk1 : pk0;
                always @(posedge clk) begin
                    pk0 <= (push[f] && wp == rp) ? din[f] : mem[rp];
                    pk1 <= (push[f] && wp == rp1) ? din[f] : mem[rp1];
                    rf  <= refill;
                    if (rst || start) begin
                        wp  <= 3'd0;
                        rp  <= 3'd0;
                        rp1 <= 3'd1;
                        n   <= 4'd0;
                        hv  <= 1'b0;
                    end else begin
                        if (push[f]) begin
                            mem[wp] <= din[f];
                            wp      <= wp + 3'd1;
                        end
                        if (refill) begin
                            hd  <= pk;
                            rp  <= rp1;
                            rp1 <= rp1 + 3'd1;
                        end
                        hv <= refill || (hv && !pop[f]);
                        n  <= n + {3'd0, push[f]} - {3'd0, refill};
                    end
                end
                assign head[f] = hd;
                assign hval[f] = hv;
                assign peek[f] = pk;
                assign refl[f] = refill;
                assign cnt[f]  = n + {3'd0, hv};
            end

            // bound reader: addresses first .. first + rows (A: downwards from c, B: upwards from b_row - 1)
            reg signed [YW+1:0] g_addr;
            reg        [YW+1:0] g_left;
            reg                 g_iss, g_neg, g_iss2, g_neg2;
            wire                g_go = (g_left != 0) && (cnt[0] + {3'd0, g_iss} + {3'd0, g_iss2} < 4'd8);
            always @(posedge clk) begin
                g_iss  <= g_go && !rst && !start;
                g_neg  <= g_addr[YW+1];                                 // address -1: rowend = 0
                g_iss2 <= g_iss && !rst && !start;
                g_neg2 <= g_neg;
                if (rst) begin
                    g_left <= {(YW + 2){1'b0}};
                end else if (start) begin
                    g_addr <= (s == 0) ? {2'b00, a_row} : {2'b00, b_row} - 1'b1;
                    g_left <= ((s == 0) ? {1'b0, a_rows} : {1'b0, b_rows}) + 1'b1;
                    if (s == 1 && b_rows == 0) g_left <= {(YW + 2){1'b0}};
                end else if (g_go) begin
                    g_addr <= (s == 0) ? g_addr - 1'b1 : g_addr + 1'b1;
                    g_left <= g_left - 1'b1;
                end
            end
            assign push[0] = g_iss2;
            assign din[0]  = {{(EW - RW){1'b0}}, g_neg2 ? {RW{1'b0}} : rowend[s]};

            // run reader: current row [lo, hi) as ptr and remaining count; the next row's bound is the
            // head of queue 0, the current row's other bound is prev
            reg                 have_prev, act, fdone;
            reg        [RW-1:0] prev, ptr, rem;
            reg        [YW:0]   rows_left, k;
            reg                 rem_z, rem_1, rows_z;   // rem == 0, rem == 1, rows_left == 0, registered
                                                        // so that the issue and row decisions are short
            reg signed [YW+1:0] y;
            reg                 r_iss, r_feed, r_step, r_iss2, r_feed2, r_step2;
            reg        [YW:0]   r_k, r_k2;
            reg                 r_last, r_last2;
            reg        [YW-1:0] r_y, r_y2;
            wire       [2*XW-1:0] r_run = run[s];            // the run issued two cycles ago
            wire [RW-1:0] nb     = head[0][RW-1:0];
            wire [RW-1:0] rem_f  = (s == 0) ? prev - nb : nb - prev;    // the next row's run count
            wire          bavail = hval[0];
            wire          room   = (cnt[1] + {3'd0, r_iss} + {3'd0, r_iss2} < 4'd8);
            wire          issue  = act && !rem_z && room;
            wire          finish = act && (rem_z || (issue && rem_1));
            wire          form   = have_prev && (!act || finish) && !rows_z && bavail;
            wire          step   = finish && !rows_z;
            always @(posedge clk) begin
                if (rst || start) begin
                    have_prev <= 1'b0;
                    act       <= 1'b0;
                    fdone     <= rst || (s == 1 && b_rows == 0);
                    rows_left <= rst ? {(YW + 1){1'b0}} : (s == 0) ? a_rows : b_rows;
                    rows_z    <= rst || ((s == 0) ? a_rows : b_rows) == {(YW + 1){1'b0}};
                    k         <= {(YW + 1){1'b1}};
                    y         <= (s == 0) ? {2'b00, a_row} + 1'b1 : {2'b00, b_row} - 1'b1;
                end else begin
                    if (!have_prev && bavail) begin
                        have_prev <= 1'b1;
                        prev      <= nb;
                    end
                    if (issue) begin
                        ptr   <= (s == 0) ? ptr + 1'b1 : ptr - 1'b1;
                        rem   <= rem - 1'b1;
                        rem_z <= rem_1;
                        rem_1 <= rem == 2;
                    end
                    if (form) begin
                        act       <= 1'b1;
                        prev      <= nb;
                        rem       <= rem_f;
                        rem_z     <= rem_f == 0;
                        rem_1     <= rem_f == 1;
                        ptr       <= (s == 0) ? nb : nb - 1'b1;
                        rows_left <= rows_left - 1'b1;
                        rows_z    <= rows_left == 1;
                        k         <= k + 1'b1;
                        y         <= (s == 0) ? y - 1'b1 : y + 1'b1;
                    end else if (finish) begin
                        act <= 1'b0;
                    end
                    if (finish && rows_z) fdone <= 1'b1;
                end
                r_iss   <= issue && !rst && !start;
                r_feed  <= issue && !(s == 1 && self_pair && k == 0);
                r_step  <= step && !rst && !start;
                r_k     <= k;
                r_last  <= finish;
                r_y     <= y[YW-1:0];
                r_iss2  <= r_iss && !rst && !start;
                r_feed2 <= r_feed;
                r_step2 <= r_step && !rst && !start;
                r_k2    <= r_k;
                r_last2 <= r_last;
                r_y2    <= r_y;
            end
            assign pop[0] = (!have_prev && bavail) || form;

            // the run issued two cycles ago: split feed and run queue (side B mirrored)
            wire [XW-1:0]        xa = r_run[XW-1:0];
            wire [XW-1:0]        xb = r_run[2*XW-1:XW];
            wire signed [CW-1:0] lo = (s == 0) ? {2'b00, xa} : {1'b0, cx2} - {2'b00, xb};
            wire signed [CW-1:0] hi = (s == 0) ? {2'b00, xb} : {1'b0, cx2} - {2'b00, xa};
            assign push[1] = r_iss2;
            assign din[1]  = {r_last2, r_k2, lo, hi};
            assign pop[1]  = pop_run[s];
            assign exhausted[s] = fdone && (cnt[1] == 4'd0) && !r_iss && !r_iss2;

            // hk: the run at the head belongs to pair kc, from the comparisons of the last cycle's head
            // and next entry with kc and kc + 1
            wire [YW:0] k_peek = peek[1][EW-2:2*CW];
            wire [YW:0] k_head = head[1][EW-2:2*CW];
            reg  [3:0]  eq4;
            reg         rf_r, adv_r;
            always @(posedge clk) begin
                eq4   <= {k_peek == kc1, k_peek == kc, k_head == kc1, k_head == kc};
                rf_r  <= refl[1];
                adv_r <= kc_adv;
            end
            wire hk = eq4[{rf_r, adv_r}];

            assign f_valid[s]            = r_iss2 && r_feed2;
            assign f_step[s]             = r_step2;
            assign f_xa[XW * s +: XW]    = xa;
            assign f_xb[XW * s +: XW]    = xb;
            assign f_y[YW * s +: YW]     = r_y2;
            if (s == 0) begin : rd
                assign rd_row_a = g_addr[YW-1:0];
                assign rd_run_a = ptr;
            end else begin : rd
                assign rd_row_b = g_addr[YW-1:0];
                assign rd_run_b = ptr;
            end
            wire unused = &{1'b0, head[0][EW-1:RW], y[YW+1:YW], refl[0], peek[0]};
        end
    endgenerate

    // merge of pair kc: the heads of both sides that belong to it are intersected, the one ending first
    // is popped; kc moves on once neither side can deliver more of it. The end comparison of the heads
    // is prepared a cycle ahead for every pair of (head, next entry), so the pop loop has no adder.
    wire                 la = sd[0].head[1][EW-1];
    wire                 lb = sd[1].head[1][EW-1];
    wire signed [CW-1:0] a0 = sd[0].head[1][2*CW-1:CW];
    wire signed [CW-1:0] a1 = sd[0].head[1][CW-1:0];
    wire signed [CW-1:0] m0 = sd[1].head[1][2*CW-1:CW];
    wire signed [CW-1:0] m1 = sd[1].head[1][CW-1:0];
    wire signed [CW-1:0] pa1 = sd[0].peek[1][CW-1:0];
    wire signed [CW-1:0] pm1 = sd[1].peek[1][CW-1:0];
    reg  [3:0]           lt4, gt4;                 // a1 < m1, a1 > m1 of the heads, by {refill A, refill B}
    always @(posedge clk) begin
        lt4 <= {pa1 < pm1, pa1 < m1, a1 < pm1, a1 < m1};
        gt4 <= {pa1 > pm1, pa1 > m1, a1 > pm1, a1 > m1};
    end
    wire a_lt = lt4[{sd[0].rf_r, sd[1].rf_r}];
    wire a_gt = gt4[{sd[0].rf_r, sd[1].rf_r}];
    wire va     = sd[0].hval[1];
    wire vb     = sd[1].hval[1];
    wire ha     = va && sd[0].hk;
    wire hb     = vb && sd[1].hk;
    wire a_past = (va && !ha) || exhausted[0];
    wire b_past = (vb && !hb) || exhausted[1];
    wire both   = ha && hb;
    // (the other head goes too when the popped one was the last of its row: nothing else can meet it)
    assign pop_run[0] = (both && (!a_gt || lb)) || (ha && b_past);
    assign pop_run[1] = (both && (!a_lt || la)) || (hb && a_past);
    wire a_done = a_past || (pop_run[0] && la);        // side A has nothing more of pair kc after this cycle
    wire b_done = b_past || (pop_run[1] && lb);
    assign kc_adv = a_done && b_done && !start;
    always @(posedge clk)
        if (rst || start) begin
            kc  <= {(YW + 1){1'b0}};
            kc1 <= {{YW{1'b0}}, 1'b1};
        end else if (kc_adv) begin
            kc  <= kc1;
            kc1 <= kc1 + 1'b1;
        end

    // overlap of the popped pair, three stages on: intersection bounds, length, sum
    reg signed [CW-1:0] a0_r, a1_r, m0_r, m1_r, lo_r, hi_r;
    reg                 both_r, both2, dbl_r, dbl2, dbl3;
    reg         [XW:0]  len_r;
    reg         [3:0]   fin;
    wire signed [CW-1:0] len = hi_r - lo_r + 1;
    always @(posedge clk) begin
        {a0_r, a1_r, m0_r, m1_r} <= {a0, a1, m0, m1};
        both_r <= both;
        dbl_r  <= !(self_pair && kc == 0);
        lo_r   <= (a0_r > m0_r) ? a0_r : m0_r;
        hi_r   <= (a1_r < m1_r) ? a1_r : m1_r;
        both2  <= both_r;
        dbl2   <= dbl_r;
        len_r  <= (both2 && hi_r >= lo_r) ? len[XW:0] : {(XW + 1){1'b0}};
        dbl3   <= dbl2;
        fin    <= {fin[2:0], exhausted[0] && exhausted[1] && !start && !rst};
        if (rst || start) begin
            overlap <= {NW{1'b0}};
            done    <= 1'b0;
            fin     <= 4'd0;
        end else begin
            overlap <= overlap + (dbl3 ? {{(NW - XW - 2){1'b0}}, len_r, 1'b0} : {{(NW - XW - 1){1'b0}}, len_r});
            done    <= fin[3];
        end
    end
    wire unused = &{1'b0, len[CW-1]};
endmodule
`default_nettype wire
