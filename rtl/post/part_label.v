// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// part_label (SPEC 4.0): the parts of a frame's line table, in three passes over its runs.
//   connect: lines y - 1 and y are swept with two pointers; each touching pair of runs is a union in the
//     entry RAM, a parent per run and always an earlier run, so a part's root is its first run (finds
//     halve their paths);
//   stats: in stream order every run's parent becomes its root (the parent's entry is final already),
//     and the root's entry becomes {1, area, key}: the area saturated at 2^16 - 1 (MIN_BLOB is 16-bit),
//     the key the index of the part's first run on its last line so far, so that keys order the parts
//     as SPEC 4.0 does (last line, then leftmost pixel);
//   select: in run order, run k is a part's key run when its root's key is k, so the parts come in
//     order: a speck (area < MIN_BLOB) is counted, the first MAX_PARTS others go to the kept list
//     {cut, root} (cut: runs_full and the key run's line >= y_f - 1), the rest are counted as dropped.
// Once done, the entry RAM answers root lookups (rt_addr -> rt_root) and the kept list kp_addr -> kp_*,
// both two cycles after the address, as the line table (tb_addr -> tb_data) does.
module part_label (clk, rst, start, n_runs, min_blob, runs_full, y_f, done, tb_addr, tb_data, parts, specks,
                   dropped, kp_addr, kp_root, kp_cut, rt_addr, rt_root);
    parameter MAX_W     = 2048;
    parameter MAX_H     = 2048;
    parameter MAX_RUNS  = 4096;
    parameter MAX_PARTS = 16;
`include "lirs_widths.vh"
    localparam PW = $clog2(MAX_PARTS + 1);         // part counts 0 .. MAX_PARTS
    localparam KD = (MAX_PARTS < 2) ? 2 : MAX_PARTS;
    localparam KW = $clog2(KD);
    localparam AW = $clog2(MAX_RUNS);              // a run's address (run counts take RW bits)
    localparam EW = 1 + 16 + AW;                   // entry: {root?, area, key} of a root, else the parent
    localparam TW = YW + 2 * XW;
    localparam [PW-1:0] PMAX = MAX_PARTS[PW-1:0];

    input  wire               clk;
    input  wire               rst;
    input  wire               start;               // the passes over n_runs runs (done falls); the
    input  wire [RW-1:0]      n_runs;              //   inputs hold until done
    input  wire [15:0]        min_blob;            // (0 and 1 alike: every root has a pixel)
    input  wire               runs_full;
    input  wire [YW-1:0]      y_f;
    output reg                done;                // idle: the results below hold (and after a reset)
    output reg  [RW-1:0]      tb_addr;             // line table: {y, xb, xa}
    input  wire [TW-1:0]      tb_data;
    output reg  [PW-1:0]      parts;
    output wire [15:0]        specks, dropped;
    input  wire [KW-1:0]      kp_addr;
    output wire [AW-1:0]      kp_root;
    output wire               kp_cut;
    input  wire [AW-1:0]      rt_addr;
    output wire [AW-1:0]      rt_root;

    lirs_check_params #(.MAX_W(MAX_W), .MAX_H(MAX_H), .MAX_RUNS(MAX_RUNS), .MAX_PARTS(MAX_PARTS)) u_check ();

    // ---------------------------------------------------------------- entry RAM and kept list
    reg  [RW-1:0] j;                               // the pass's run
    reg           j_end, j_ne, nr_zero;            // j == n_runs; j + 1 == n_runs and n_runs == 0,
    always @(posedge clk)                          //   registered: j is steady a cycle before it steps
        {j_ne, nr_zero} <= {j + 1'b1 == n_runs, n_runs == {RW{1'b0}}};
    reg  [XW-1:0] ja, jb;                          // run j (connect)
    reg           in_line;                         // line0 / cur_y hold the line of the last run seen
    reg  [YW-1:0] cur_y;
    reg  [AW-1:0] x, rj, p;                        // entry addresses: x the find's run, or the root
    reg           e_we;
    reg  [AW-1:0] e_wa, e_ra;
    reg  [EW-1:0] e_wd;
    wire [EW-1:0] e_q;
    sdp_ram #(.DEPTH(MAX_RUNS), .DW(EW)) u_entry (
        .clk(clk), .we(e_we), .waddr(e_wa), .wdata(e_wd), .raddr(done ? rt_addr : e_ra), .rdata(e_q));
    reg  [AW-1:0] rt_a1, rt_a2;                     // the lookup's address beside the RAM's latency
    always @(posedge clk) {rt_a2, rt_a1} <= {rt_a1, rt_addr};
    assign rt_root = e_q[EW-1] ? rt_a2 : e_q[AW-1:0];
    // the passes read both RAMs a cycle later still, from registers: no RAM output reaches the state
    reg  [EW-1:0] e_r;
    reg  [TW-1:0] tb_r;
    always @(posedge clk) {e_r, tb_r} <= {e_q, tb_data};
    // and the comparisons the passes branch on, from those registers a cycle later (their other
    // operands hold while a read waits, and the RAMs' outputs while their addresses do)
    reg           link_j, link_x, link_p, r_before, r_touch, r_ynew, r_yadj;
    always @(posedge clk) begin
        link_j   <= e_r[AW-1:0] == j[AW-1:0];
        link_x   <= e_r[AW-1:0] == x;
        link_p   <= e_r[AW-1:0] == p;
        r_before <= {1'b0, tb_r[XW +: XW]} + 1'b1 < {1'b0, ja};     // the run ends before run j's pixels
        r_touch  <= {1'b0, tb_r[0 +: XW]} <= {1'b0, jb} + 1'b1;     // ... starts no later than one past it
        r_ynew   <= !in_line || tb_r[2*XW +: YW] != cur_y;
        r_yadj   <= in_line && tb_r[2*XW +: YW] == cur_y + 1'b1;
    end
    wire          e_root = e_r[EW-1];
    wire [AW-1:0] e_link = e_r[AW-1:0];            // key of a root, else parent or root

    reg           k_we;
    reg  [KW-1:0] k_wa;
    reg  [AW:0]   k_wd;
    wire [AW:0]   k_q;
    sdp_ram #(.DEPTH(KD), .DW(AW + 1)) u_kept (
        .clk(clk), .we(k_we), .waddr(k_wa), .wdata(k_wd), .raddr(kp_addr), .rdata(k_q));
    assign {kp_cut, kp_root} = k_q;

    // ---------------------------------------------------------------- the passes
    localparam [4:0] IDLE = 5'd0, WAIT = 5'd1,
                     C_RUN = 5'd2, C_GOT_RUN = 5'd3, C_ADV = 5'd4, C_GOT_ADV = 5'd5, C_TOUCH = 5'd6,
                     C_FIND = 5'd7, C_GOT_P = 5'd8, C_GOT_PP = 5'd9, C_UNION = 5'd10, C_NEXT_K = 5'd11,
                     S_RUN = 5'd12, S_GOT = 5'd13, S_GOT_P = 5'd14, S_GOT_R = 5'd15, S_UPDATE = 5'd16,
                     L_RUN = 5'd17, L_GOT = 5'd18, L_GOT_R = 5'd19, L_CHECK = 5'd20;
    reg  [4:0]    st, ret;
    reg  [1:0]    wait_n;
    reg  [RW-1:0] k, i, pe, line0;                // run indices: connect: k and i on line y - 1
    reg  [RW-1:0] n_specks, n_dropped;             // at most MAX_RUNS parts
    assign specks  = {{(16 - RW){1'b0}}, n_specks};
    assign dropped = {{(16 - RW){1'b0}}, n_dropped};
    reg  [XW:0]   len;
    reg  [EW-2:0] er;                              // area and key of root r
    reg           er_j;                            // er's key is run j
    wire [15:0]   er_area = er[AW +: 16];
    wire [AW-1:0] er_key = er[AW-1:0];
    wire [YW-1:0] t_y = tb_r[2*XW +: YW];
    wire [XW-1:0] t_xb = tb_r[XW +: XW], t_xa = tb_r[0 +: XW];
    wire [XW:0]   t_len = {1'b0, t_xb} - {1'b0, t_xa} + 1'b1;
    wire [15:0]   t_area = {{(15 - XW){1'b0}}, t_len};
    wire [16:0]   sum = {1'b0, er_area} + {{(16 - XW){1'b0}}, len};

    task read(input [RW-1:0] ta, input [AW-1:0] ea, input [4:0] then);
        begin
            tb_addr <= ta;
            e_ra    <= ea;
            wait_n  <= 2'd3;                       // data and comparisons four cycles after the address
            ret     <= then;
            st      <= WAIT;
        end
    endtask
    task first_j;
        begin
            j     <= {RW{1'b0}};
            j_end <= nr_zero;
        end
    endtask
    task next_j;
        begin
            j     <= j + 1'b1;
            j_end <= j_ne;
        end
    endtask
    task write(input [AW-1:0] a, input [EW-1:0] d);
        begin
            e_we <= 1'b1;
            e_wa <= a;
            e_wd <= d;
        end
    endtask

    always @(posedge clk) begin
        e_we <= 1'b0;
        k_we <= 1'b0;
        if (rst) begin
            st     <= IDLE;
            done   <= 1'b1;
            parts  <= {PW{1'b0}};
            n_specks  <= {RW{1'b0}};
            n_dropped <= {RW{1'b0}};
        end else case (st)
            IDLE: if (start) begin
                done      <= 1'b0;
                parts     <= {PW{1'b0}};
                n_specks  <= {RW{1'b0}};
                n_dropped <= {RW{1'b0}};
                j         <= {RW{1'b0}};
                j_end     <= n_runs == {RW{1'b0}};  // n_runs may come with start (then held)
                in_line   <= 1'b0;
                st        <= C_RUN;
            end
            WAIT: if (wait_n != 2'd0) wait_n <= wait_n - 2'd1;
                  else st <= ret;
            // connect: run j, then the runs of line y - 1 from i on that it touches
            C_RUN: if (j_end) begin
                first_j;
                in_line <= 1'b0;
                st      <= S_RUN;
            end else read(j, e_ra, C_GOT_RUN);
            C_GOT_RUN: begin
                ja <= t_xa;
                jb <= t_xb;
                if (r_ynew) begin                  // line y - 1 is the last line when it is adjacent
                    i       <= r_yadj ? line0 : j;
                    pe      <= j;
                    line0   <= j;
                    cur_y   <= t_y;
                    in_line <= 1'b1;
                end
                write(j[AW-1:0], {1'b0, 16'd0, j[AW-1:0]});   // a root until a union
                rj <= j[AW-1:0];
                st <= C_ADV;
            end
            C_ADV: if (i == pe) st <= C_NEXT_K; else read(i, e_ra, C_GOT_ADV);
            C_GOT_ADV: if (r_before) begin            // ends before j: before every later run
                i  <= i + 1'b1;
                st <= C_ADV;
            end else begin
                k  <= i;
                st <= C_TOUCH;
            end
            C_TOUCH: if (r_touch) begin               // run k (in tb_r) touches run j
                x  <= k[AW-1:0];
                st <= C_FIND;
            end else st <= C_NEXT_K;
            C_FIND: read(tb_addr, x, C_GOT_P);    // tb_r keeps run k
            C_GOT_P: if (link_x) st <= C_UNION;
                     else begin
                         p <= e_link;
                         read(tb_addr, e_link, C_GOT_PP);
                     end
            C_GOT_PP: begin                        // path halving: x's parent becomes its grandparent
                write(x, {1'b0, 16'd0, e_link});
                x  <= e_link;
                st <= link_p ? C_UNION : C_FIND;
            end
            C_UNION: begin                         // x: the root of run k; the later root joins the earlier
                if (x < rj) write(rj, {1'b0, 16'd0, x});
                if (rj < x) write(x, {1'b0, 16'd0, rj});
                if (x < rj) rj <= x;
                k  <= k + 1'b1;
                if (k + 1'b1 != pe) read(k + 1'b1, e_ra, C_TOUCH);
                else begin
                    next_j;
                    st <= C_RUN;
                end
            end
            C_NEXT_K: begin
                next_j;
                st <= C_RUN;
            end
            // stats: roots final, each root's area and key
            S_RUN: if (j_end) begin
                first_j;
                st <= L_RUN;
            end else read(j, j[AW-1:0], S_GOT);
            S_GOT: begin
                len <= t_len;
                if (r_ynew) begin
                    line0   <= j;
                    cur_y   <= t_y;
                    in_line <= 1'b1;
                end
                if (link_j) begin                      // a root: its own first run
                    write(j[AW-1:0], {1'b1, t_area, j[AW-1:0]});
                    next_j;
                    st <= S_RUN;
                end else begin
                    p <= e_link;
                    read(tb_addr, e_link, S_GOT_P);
                end
            end
            S_GOT_P: begin
                x <= e_root ? p : e_link;
                write(j[AW-1:0], {1'b0, 16'd0, e_root ? p : e_link});
                if (e_root) begin
                    er <= e_r[EW-2:0];
                    st <= S_UPDATE;
                end else read(tb_addr, e_link, S_GOT_R);
            end
            S_GOT_R: begin
                er <= e_r[EW-2:0];
                st <= S_UPDATE;
            end
            S_UPDATE: begin                        // run j is its part's first on this line unless the key is
                write(x, {1'b1, sum[16] ? 16'hffff : sum[15:0], (er_key >= line0[AW-1:0]) ? er_key : j[AW-1:0]});
                next_j;
                st <= S_RUN;
            end
            // select: the parts in order, at their key runs
            L_RUN: if (j_end) begin
                done <= 1'b1;
                st   <= IDLE;
            end else read(j, j[AW-1:0], L_GOT);
            L_GOT: begin                           // tb_r keeps run j until L_CHECK
                if (e_root) begin
                    x    <= j[AW-1:0];
                    er   <= e_r[EW-2:0];
                    er_j <= link_j;
                    st   <= L_CHECK;
                end else begin
                    x <= e_link;
                    read(tb_addr, e_link, L_GOT_R);
                end
            end
            L_GOT_R: begin
                er   <= e_r[EW-2:0];
                er_j <= link_j;
                st   <= L_CHECK;
            end
            default: begin                         // L_CHECK
                if (er_j) begin
                    if (er_area < min_blob) n_specks <= n_specks + 1'b1;
                    else if (parts != PMAX) begin
                        k_we  <= 1'b1;
                        k_wa  <= parts[KW-1:0];
                        k_wd  <= {runs_full && {1'b0, t_y} + 1'b1 >= {1'b0, y_f}, x};
                        parts <= parts + 1'b1;
                    end else n_dropped <= n_dropped + 1'b1;
                end
                next_j;
                st <= L_RUN;
            end
        endcase
    end
endmodule
`default_nettype wire
