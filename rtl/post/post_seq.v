// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// post_seq: the post-frame engine (reference/lirs/program/isa.py). It runs the program compiled from
// post_frame.lst one instruction at a time, one 16-bit limb per cycle, on a register file of 16-bit
// words: read ports A and B (two copies of the file), one write port.
//
// An instruction is fetched (the ROM's two registers), decoded (the operands' base addresses), then
// issues its slots, one a cycle; a slot reads at most one limb per port. A slot's stages, by the cycle
// after its issue: 2 the operand limbs, 3-4 the multiplier's registers (the limbs wait beside it),
// 5 the operands selected (a limb, 0, or the sign extension), 6 the ALU result, 7 the write (register
// file, output port or idx). The next instruction is fetched during the last slots and issues once
// nothing it may read is still being written.
//
// Slots: ADD SUB AND OR CMP IN OUT: n (limb j of each operand); IDX: 1; BITLEN: na, from the top limb;
// SHIFT: one for the top limb (the sign) and the count, then n + 1 (output limb j - 1 from the source
// limbs j - 1 + q and j + q, s = 16 q + r); MUL: per result column k the products a_i b_(k-i), then one
// slot that subtracts the two's complement corrections -[a < 0] b_(k-na) - [b < 0] a_(k-nb) and writes
// limb k. MUL and SHIFT never overwrite an operand (the compiler's rule).
module post_seq #(
    parameter PROG_DEPTH = 512,
    parameter REGS_DEPTH = 1024,
    parameter AW         = 10,                         // an address (isa.ADDR_W, REMC_ADDR_W)
    parameter PW         = 17 + 3 * AW,                // instruction word (isa.word_w)
    parameter [PROG_DEPTH*PW-1:0] PROG = 0,            // the program, word 0 first
    parameter [REGS_DEPTH*16-1:0] REGS = 0             // the register file's initial image (constants)
) (
    input  wire        clk,
    input  wire        rst,
    output wire [AW-1:0]  in_addr,                        // input ports: data three cycles after the address
    input  wire [15:0] in_data,
    output reg         out_we,                         // output ports
    output reg  [AW-1:0]  out_addr,
    output reg  [15:0] out_data,
    output wire        ev_valid,                       // an event waits for ev_ready
    output wire [3:0]  ev_code,
    input  wire        ev_ready,
    input  wire        ext_en,                         // during an event, another unit uses the register
    input  wire [AW-1:0]  ext_ra, ext_rb,                 // file: both read ports and the write port
    output wire [15:0] ext_da, ext_db,
    input  wire        ext_we,
    input  wire [AW-1:0]  ext_wa,
    input  wire [15:0] ext_wd
);
    // the instruction's fields (isa.fields): op, d, a, b, n, na, nb, sa, sb, xa, rs
    localparam F_D = 4, F_A = F_D + AW, F_B = F_A + AW, F_N = F_B + AW, F_NA = F_N + 3, F_NB = F_NA + 3,
               F_SA = F_NB + 3, F_XA = F_SA + 2;
    localparam PCW = $clog2(PROG_DEPTH);
    localparam RAW = $clog2(REGS_DEPTH);
    localparam [3:0] O_ADD = 4'd0, O_SUB = 4'd1, O_AND = 4'd2, O_OR = 4'd3, O_MUL = 4'd4, O_SHIFT = 4'd5,
                     O_BITLEN = 4'd6, O_CMP = 4'd7, O_IN = 4'd8, O_OUT = 4'd9, O_IDX = 4'd10, O_BR = 4'd11,
                     O_CALL = 4'd12, O_RET = 4'd13, O_EV = 4'd14;
    localparam DRAIN = 4'd7;                           // last slot's issue to the first read that sees it

    // ---------------------------------------------------------------- fetch and decode
    reg  [PCW-1:0] pc, rom_addr;
    wire [PW-1:0]  rom_q;
    sdp_ram #(.DEPTH(PROG_DEPTH), .DW(PW), .INIT(PROG)) u_rom (
        .clk(clk), .we(1'b0), .waddr({PCW{1'b0}}), .wdata({PW{1'b0}}), .raddr(rom_addr), .rdata(rom_q));

    reg  [3:0]     op;
    reg  [AW-1:0]     f_d, f_b;                           // the instruction's fields
    reg  [AW-1:0]     f_a, f_an, a_first;                 // f_an: + na - 1, SHIFT's and BITLEN's first slot
    reg            f_xa;
    reg  [3:0]     n1, na1, nb1;                       // limb counts 1 .. 8 (BR: n1 holds the condition)
    reg  [2:0]     nm1, nam1, nbm1;                    // the counts - 1 (as encoded)
    reg            f_sa, f_sb, f_rs;
    reg  [AW-1:0]     base_a;                             // f_a, + idx when indexed
    reg            c_sub, c_mul, c_shift, c_blen, c_logic, c_or;   // the operation, decoded (ALU, slots)
    reg  [AW-1:0]     idx;

    localparam [2:0] S_FETCH = 3'd0, S_DECODE = 3'd1, S_ISSUE = 3'd2, S_COUNT = 3'd3, S_EVENT = 3'd4, S_PRE = 3'd5;
    reg  [2:0]     state;
    reg  [3:0]     wait_n;                             // FETCH: the ROM's latency; COUNT: the count's
    reg  [3:0]     busy_n;                             // cycles until the last slot's write is done
    reg  [PCW-1:0] stack [0:3];
    reg  [1:0]     sp;
    reg            fl_n, fl_z;                         // flags of the last ALU instruction

    // ---------------------------------------------------------------- slot generator (state of the next slot)
    reg  [3:0]        j;                               // result limb; MUL: the column
    reg  signed [5:0] oa, ob;                          // limb offsets of the reads on ports A and B
    reg  [AW-1:0]        aa, ab;                          // their addresses, kept beside them (no adder in
    function [AW-1:0] at(input [AW-1:0] base, input signed [5:0] off);   // front of the register file)
        at = base + {{(AW-6){off[5]}}, off};
    endfunction
    wire signed [5:0] oa_step = oa + $signed({{5{c_blen}}, 1'b1});  // BITLEN steps down the limbs, else up
    wire [AW-1:0]        aa_step = aa + {{(AW-1){c_blen}}, 1'b1};
    reg  [2:0]        pairs;                           // MUL: products left in the column after this one
    reg               more;                            // pairs != 0
    reg               col;                             // MUL: the column's correction-and-write slot
    reg               pre;                             // SHIFT: the sign-and-count slot
    reg  [3:0]        sr;                              // SHIFT: r = s mod 16
    // SHIFT: q = s >> 4, held to -16 .. 16 (farther, every limb is 0 or the sign)
    function signed [5:0] q_of(input signed [11:0] q);
        q_of = (q < -12'sd16) ? -6'sd16 : (q > 12'sd16) ? 6'sd16 : q[5:0];
    endfunction
    wire signed [5:0] sna = $signed({2'b00, na1});
    wire signed [5:0] snb = $signed({2'b00, nb1});
    // MUL, column k: products a_i b_(k-i) for i = lo .. hi, kept incrementally: the next column's lo
    // grows once k >= nb - 1, its hi while k < na - 1
    reg  [3:0]        m_lo;
    reg  signed [4:0] m_cnt;                           // hi - lo
    reg  signed [5:0] m_obs;                           // k - lo: the column's first b-limb
    reg  signed [5:0] k_a, k_b, k_a1, k_b1;            // k - na, k - nb, and + 1 (= -ca, -cb)
    reg               inc_lo, inc_hi;                  // the next column's k >= nb - 1, k < na - 1
    reg  [3:0]        nx_lo;                           // the next column's, a cycle after the column began
    reg  signed [4:0] nx_cnt;                          // (a column with products has a cycle before its
    reg  signed [5:0] nx_obs;                          //  last slot; the one without is the last)
    reg  [AW-1:0]        nx_aa, nx_ab;                    // and its first product's addresses
    always @(posedge clk) begin
        nx_lo  <= m_lo + {3'd0, inc_lo};
        nx_cnt <= m_cnt + $signed({4'd0, inc_hi}) - $signed({4'd0, inc_lo});
        nx_obs <= m_obs + 6'sd1 - $signed({5'd0, inc_lo});
        nx_aa  <= base_a + {{(AW-4){1'b0}}, m_lo} + {{(AW-1){1'b0}}, inc_lo};
        nx_ab  <= at(f_b, m_obs) + {{(AW-1){1'b0}}, ~inc_lo};
    end
    // the correction addresses of column k, base_a + k - nb and f_b + k - na, and of column k + 1 (the
    // last column's own reads), counted along the columns
    reg  [AW-1:0]        f_am, f_am1, cor_a, cn_a, cor_b, cn_b;
    reg  [AW-1:0]        f_aq, sh_a;                      // SHIFT: the first A address, base_a + q
    wire signed [5:0] f_q = q_of($signed({{(12-AW){f_b[AW-1]}}, f_b}) >>> 4);   // SHIFT by a constant: its limb offset
    // the slot issued this cycle
    wire       issuing   = (state == S_ISSUE);
    reg  [3:0] j_end;                                  // j of the last slot (MUL: of the last column)
    wire       last_slot = (j == j_end) && (c_mul ? col : c_shift ? !pre : 1'b1);
    wire       in_a   = (oa >= 0) && (oa < sna);       // the A limb exists (else 0 below, the sign above)
    wire       in_b   = (ob >= 0) && (ob < snb);
    wire       reads_a = (op != O_IN);
    wire       lanes  = (op == O_ADD) || (op == O_SUB) || (op == O_AND) || (op == O_OR) || (op == O_CMP);
    wire       s_res  = c_mul ? col : c_shift ? (!pre && j != 4'd0) :
                        c_blen ? last_slot : lanes;
    wire       s_out  = (op == O_OUT);
    wire       s_idx  = (op == O_IDX);
    wire       s_in   = (op == O_IN);
    // a slot's tag: flags for its stages, the result limb it writes, BITLEN's source limb
    localparam T_V = 24, T_RES = 23, T_WR = 22, T_OUT = 21, T_IDX = 20, T_R0 = 19, T_LAST = 18, T_PROD = 17,
               T_COL = 16, T_CA = 15, T_CB = 14, T_PRE = 13, T_ALO = 12, T_AHI = 11, T_BX = 10, T_TA = 9,
               T_TB = 8, TW = 25;
    wire [TW-1:0] t_in = {issuing,                                       // valid
                          s_res, (s_res && op != O_CMP) || s_in, s_out, s_idx,   // result limb, write, output, idx
                          c_shift ? (j == 4'd1) : c_blen ? 1'b1 : (j == 4'd0),  // first result
                          last_slot, c_mul && !col, c_mul && col,
                          f_sb && in_a, f_sa && in_b,                    // MUL's corrections by a and by b
                          c_shift && pre,                                // SHIFT's top-limb slot
                          reads_a && oa < 0, reads_a && oa >= sna,       // A limb below 0 / above the top
                          lanes && !in_b,                                // B limb above the top
                          reads_a && oa == $signed({3'd0, nam1}), ob == $signed({3'd0, nbm1}),  // top limbs
                          c_shift ? j - 4'd1 : c_blen ? 4'd0 : j, oa[3:0]};
    assign in_addr = aa;

    // ---------------------------------------------------------------- register file
    reg            w_we;
    reg  [AW-1:0]     w_addr;
    reg  [15:0]    w_data;
    wire [15:0]    rd_a, rd_b;
    wire           ext = ext_en && (state == S_EVENT);  // the engine's own pipeline is empty then
    wire [AW-1:0]     ra = ext ? ext_ra : aa, rb = ext ? ext_rb : ab, wa = ext ? ext_wa : w_addr;
    wire           we = ext ? ext_we : w_we;
    wire [15:0]    wd = ext ? ext_wd : w_data;
    sdp_ram #(.DEPTH(REGS_DEPTH), .DW(16), .INIT(REGS)) u_ra (
        .clk(clk), .we(we), .waddr(wa[RAW-1:0]), .wdata(wd), .raddr(ra[RAW-1:0]), .rdata(rd_a));
    sdp_ram #(.DEPTH(REGS_DEPTH), .DW(16), .INIT(REGS)) u_rb (
        .clk(clk), .we(we), .waddr(wa[RAW-1:0]), .wdata(wd), .raddr(rb[RAW-1:0]), .rdata(rd_b));
    assign ext_da = rd_a;
    assign ext_db = rd_b;

    // ---------------------------------------------------------------- the slot's stages
    reg  [TW-1:0] tg1, tg2, tg3, tg4, tg5;
    reg  [15:0]   a3, a4, b3, b4;                      // operand limbs beside the multiplier
    wire [31:0]   prod;
    mult16 u_mul (.clk(clk), .a(rd_a), .b(rd_b), .p(prod));
    always @(posedge clk) begin
        {tg1, tg2, tg3, tg4, tg5} <= rst ? {5 * TW{1'b0}} : {t_in, tg1, tg2, tg3, tg4};
        a3 <= rd_a;
        b3 <= rd_b;
        a4 <= s_in ? in_data : a3;
        b4 <= b3;
    end
    reg  signed [5:0] cq, cq1;                         // SHIFT: q of a count read from the register file,
    reg  [AW-1:0]        cq_a;                            // and a cycle later with its first A address
    always @(posedge clk) begin
        cq   <= q_of($signed(b3[15:4]));
        cq1  <= cq;
        cq_a <= at(base_a, cq);
    end

    // cycle 4: the operands (a limb, 0, or the sign seen so far)
    reg         sign_a, sign_b;
    reg  [15:0] va, vb;
    reg  [31:0] pv;
    always @(posedge clk) begin
        if (tg4[T_V] && (tg4[T_TA] || tg4[T_PRE])) sign_a <= a4[15];
        if (tg4[T_V] && tg4[T_TB]) sign_b <= b4[15];
        va <= tg4[T_ALO] ? 16'd0 : tg4[T_AHI] ? {16{f_sa & sign_a}} : a4;
        // IN OUT IDX pass A through the adder (B = 0)
        vb <= (tg4[T_BX] ? {16{f_sb & sign_b}} : (tg4[T_OUT] || tg4[T_IDX] || s_in) ? 16'd0 : b4) ^ {16{c_sub}};
        // MUL: a product, or the negated sum of the column's corrections (registered: no carry chain
        // feeds the accumulator's)
        pv <= tg4[T_COL] ? ~({16'd0, (tg4[T_CA] && sign_b) ? a4 : 16'd0} + {16'd0, (tg4[T_CB] && sign_a) ? b4 : 16'd0})
                         : prod;
    end

    // cycle 5: the ALU
    wire       x_v = tg5[T_V], x_res = tg5[T_RES], x_wr = tg5[T_WR], x_out = tg5[T_OUT], x_idx = tg5[T_IDX];
    wire       x_r0 = tg5[T_R0], x_last = tg5[T_LAST], x_prod = tg5[T_PROD], x_col = tg5[T_COL];
    wire       x_pre = tg5[T_PRE];
    wire [3:0] x_wj = tg5[7:4], x_src = tg5[3:0];
    reg         carry, found, zacc, res_v, res_r0, res_last;
    reg  signed [39:0] acc;
    reg  [15:0] prev;
    reg  [7:0]  blen;
    wire [16:0] sum = {1'b0, va} + {1'b0, vb} + {16'd0, x_r0 ? c_sub : carry};
    // MUL: acc + a product, or acc - the corrections' sum
    wire signed [39:0] acc_n = acc + (x_prod ? {8'd0, pv} : {8'hff, pv}) + {39'd0, !x_prod};
    wire [31:0] sh2 = {va, prev} >> sr;
    reg  [4:0]  bl16;
    integer     bi;
    always @* begin
        bl16 = 5'd0;
        for (bi = 0; bi < 16; bi = bi + 1)
            if (va[bi]) bl16 = bi[4:0] + 5'd1;
    end
    wire        b_top = (x_src == {1'b0, nam1});       // BITLEN: its first slot
    wire        b_hit = (va != 16'd0) && (b_top || !found);
    wire [7:0]  b_val = b_hit ? {x_src, 4'd0} + {3'd0, bl16} : b_top ? 8'd0 : blen;
    // cycle 6: the result limb (every unit's output registered)
    reg  [15:0] u_sum, u_acc, u_sh, u_logic;
    reg  [7:0]  u_blen;
    reg         y_v, y_wr, y_out, y_idx, y_res, y_r0, y_last;
    reg  [3:0]  y_wj;
    wire [15:0] res = c_mul ? u_acc : c_shift ? u_sh : c_blen ? {8'd0, u_blen} : c_logic ? u_logic : u_sum;
    always @(posedge clk) begin
        if (x_v) begin
            carry <= sum[16];
            if (x_prod || x_col) acc <= x_col ? acc_n >>> 16 : acc_n;
            prev  <= x_pre ? 16'd0 : va;
            found <= b_hit || (!b_top && found);
            blen  <= b_val;
        end
        if (state == S_DECODE) acc <= 40'sd0;
        u_sum   <= sum[15:0];
        u_acc   <= acc_n[15:0];
        u_sh    <= sh2[15:0];
        u_logic <= c_or ? va | vb : va & vb;
        u_blen  <= b_val;
        {y_v, y_wr, y_out, y_idx, y_res, y_r0, y_last, y_wj} <= {x_v && !rst, x_wr, x_out, x_idx, x_res, x_r0, x_last, x_wj};
        w_we     <= y_v && y_wr && !rst;
        w_addr   <= f_d + {{(AW-4){1'b0}}, y_wj};
        w_data   <= res;
        out_we   <= y_v && y_out && !rst;
        out_addr <= f_d + {{(AW-4){1'b0}}, y_wj};
        out_data <= res;
        if (y_v && y_idx) idx <= u_sum[AW-1:0];
        // the flags a cycle later, from the registered result
        res_v    <= y_v && y_res && !rst;
        res_r0   <= y_r0;
        res_last <= y_last;
        if (res_v) begin
            zacc <= (res_r0 || zacc) && w_data == 16'd0;
            if (res_last) begin
                fl_n <= w_data[15];
                fl_z <= (res_r0 || zacc) && w_data == 16'd0;
            end
        end
    end

    // ---------------------------------------------------------------- sequencer
    wire [2:0] cond = n1[2:0];
    wire       take = (cond == 3'd0) || (cond == 3'd1 && fl_n) || (cond == 3'd2 && !fl_n) ||
                      (cond == 3'd3 && fl_z) || (cond == 3'd4 && !fl_z) || (cond == 3'd5 && (fl_n || fl_z)) ||
                      (cond == 3'd6 && !fl_n && !fl_z);
    assign ev_valid = (state == S_EVENT);
    assign ev_code  = f_a[3:0];

    task fetch(input [PCW-1:0] target);
        begin
            pc       <= target;
            rom_addr <= target;
            wait_n   <= 4'd2;
            state    <= S_FETCH;
        end
    endtask

    always @(posedge clk) begin
        if (busy_n != 4'd0) busy_n <= busy_n - 4'd1;
        if (rst) begin
            sp     <= 2'd0;
            busy_n <= 4'd0;
            fetch({PCW{1'b0}});
        end else begin
            case (state)
                // the next word waits until the last instruction's slots are past the ALU (they read its
                // fields)
                S_FETCH: if (wait_n != 4'd0) wait_n <= wait_n - 4'd1;
                else if (busy_n <= 4'd2) begin
                    op     <= rom_q[3:0];
                    f_d    <= rom_q[F_D +: AW];
                    f_a    <= rom_q[F_A +: AW];
                    f_an   <= rom_q[F_A +: AW] + {{(AW-3){1'b0}}, rom_q[F_NA +: 3]};
                    f_xa   <= rom_q[F_XA];
                    f_b    <= rom_q[F_B +: AW];
                    n1     <= (rom_q[3:0] == O_BR) ? {1'b0, rom_q[F_N +: 3]} : {1'b0, rom_q[F_N +: 3]} + 4'd1;
                    na1    <= {1'b0, rom_q[F_NA +: 3]} + 4'd1;
                    nm1    <= rom_q[F_N +: 3];
                    nam1   <= rom_q[F_NA +: 3];
                    nbm1   <= rom_q[F_NB +: 3];
                    nb1    <= {1'b0, rom_q[F_NB +: 3]} + 4'd1;
                    f_sa   <= rom_q[F_SA];
                    f_sb   <= rom_q[F_SA + 1];
                    f_rs   <= rom_q[F_XA + 1];
                    c_sub   <= (rom_q[3:0] == O_SUB) || (rom_q[3:0] == O_CMP);
                    c_mul   <= (rom_q[3:0] == O_MUL);
                    c_shift <= (rom_q[3:0] == O_SHIFT);
                    c_blen  <= (rom_q[3:0] == O_BITLEN);
                    c_logic <= (rom_q[3:0] == O_AND) || (rom_q[3:0] == O_OR);
                    c_or    <= (rom_q[3:0] == O_OR);
                    state  <= S_PRE;
                end
                S_PRE: begin                                 // the addresses without the index
                    j_end   <= (op == O_IDX) ? 4'd0 : c_shift ? n1 : c_blen ? {1'b0, nam1} : {1'b0, nm1};
                    a_first <= (c_shift || c_blen) ? f_an : f_a;
                    f_aq    <= at(f_a, f_q);
                    f_am    <= f_a + {{(AW-3){1'b1}}, ~nbm1};
                    f_am1   <= f_a - {{(AW-3){1'b0}}, nbm1};
                    cor_b   <= f_b + {{(AW-3){1'b1}}, ~nam1};
                    cn_b    <= f_b - {{(AW-3){1'b0}}, nam1};
                    state   <= S_DECODE;
                end
                // the first slot's offsets; an instruction goes on once the last one's writes and flags
                // are done
                S_DECODE: begin
                    j     <= 4'd0;
                    col   <= 1'b0;
                    pre   <= (op == O_SHIFT);
                    pairs <= 3'd0;                     // MUL column 0: the one product a_0 b_0
                    more  <= 1'b0;
                    m_lo  <= 4'd0;
                    m_cnt <= 5'sd0;
                    m_obs <= 6'sd0;
                    k_a   <= {3'b111, ~nam1};
                    k_b   <= {3'b111, ~nbm1};
                    k_a1  <= -$signed({3'd0, nam1});
                    k_b1  <= -$signed({3'd0, nbm1});
                    inc_hi <= (na1 > 4'd1);
                    inc_lo <= (nb1 == 4'd1);
                    oa    <= (op == O_SHIFT || op == O_BITLEN) ? sna - 6'sd1 : 6'sd0;
                    ob    <= 6'sd0;
                    aa    <= a_first + (f_xa ? idx : {AW{1'b0}});
                    ab    <= f_b;
                    sr    <= f_b[3:0];
                    base_a <= f_a + (f_xa ? idx : {AW{1'b0}});   // after the last instruction's IDX
                    cor_a  <= f_am + (f_xa ? idx : {AW{1'b0}});
                    sh_a   <= f_aq + (f_xa ? idx : {AW{1'b0}});
                    cn_a   <= f_am1 + (f_xa ? idx : {AW{1'b0}});
                    if (busy_n == 4'd0 || (busy_n == 4'd1 && op != O_BR))     // BR: the flags too
                        case (op)
                            O_BR:   fetch(take ? f_d[PCW-1:0] : pc + 1'b1);
                            O_CALL: begin
                                stack[sp] <= pc + 1'b1;
                                sp <= sp + 2'd1;
                                fetch(f_d[PCW-1:0]);
                            end
                            O_RET: begin
                                sp <= sp - 2'd1;
                                fetch(stack[sp - 2'd1]);
                            end
                            O_EV:   state <= S_EVENT;
                            default: state <= S_ISSUE;
                        endcase
                end
                S_ISSUE: begin
                    // decoded flags, not op: they spare the slot's enables a comparison
                    if (c_mul) begin
                        if (!col && more) begin               // the column's next product
                            pairs <= pairs - 3'd1;
                            more  <= (pairs != 3'd1);
                            {oa, aa} <= {oa_step, aa_step};
                            {ob, ab} <= {ob - 6'sd1, ab - {{(AW-1){1'b0}}, 1'b1}};
                        end else if (!col) begin                     // its corrections and limb k
                            col <= 1'b1;
                            oa  <= k_b;
                            ob  <= k_a;
                            aa  <= cor_a;
                            ab  <= cor_b;
                        end else begin                               // the next column
                            j     <= j + 4'd1;
                            m_lo  <= nx_lo;
                            m_cnt <= nx_cnt;
                            m_obs <= nx_obs;
                            {k_a, k_a1} <= {k_a1, k_a1 + 6'sd1};
                            {k_b, k_b1} <= {k_b1, k_b1 + 6'sd1};
                            inc_hi <= (k_a < -6'sd2);
                            inc_lo <= (k_b >= -6'sd2);
                            pairs <= nx_cnt[2:0];
                            more  <= (nx_cnt[2:0] != 3'd0);
                            col   <= nx_cnt[4];                      // no products (the last column)
                            oa    <= nx_cnt[4] ? k_b1 : $signed({2'b00, nx_lo});
                            ob    <= nx_cnt[4] ? k_a1 : nx_obs;
                            aa    <= nx_cnt[4] ? cn_a : nx_aa;
                            ab    <= nx_cnt[4] ? cn_b : nx_ab;
                            {cor_a, cn_a} <= {cn_a, cn_a + {{(AW-1){1'b0}}, 1'b1}};
                            {cor_b, cn_b} <= {cn_b, cn_b + {{(AW-1){1'b0}}, 1'b1}};
                        end
                    end else if (c_shift && pre) begin
                        pre <= 1'b0;
                        oa  <= f_q;
                        aa  <= sh_a;
                        if (f_rs) begin                              // the count: cq_a, five cycles on
                            wait_n <= 4'd4;
                            state  <= S_COUNT;
                        end
                    end else begin                                   // the next limb
                        j  <= j + 4'd1;
                        {oa, aa} <= {oa_step, aa_step};
                        if (!c_shift && !c_blen) {ob, ab} <= {ob + 6'sd1, ab + {{(AW-1){1'b0}}, 1'b1}};
                    end
                    if (last_slot) begin                            // fetch the next one meanwhile
                        busy_n <= DRAIN;
                        fetch(pc + 1'b1);
                    end
                end
                S_COUNT: if (wait_n != 4'd0) wait_n <= wait_n - 4'd1;
                else begin
                    oa    <= cq1;
                    aa    <= cq_a;
                    sr    <= b3[3:0];
                    state <= S_ISSUE;
                end
                default: if (ev_ready) fetch(pc + 1'b1);            // S_EVENT
            endcase
        end
    end
    wire unused = &{1'b0, sh2[31:16], tg5[T_CA:T_CB], tg5[T_ALO:T_TB], f_a[AW-1:4]};
endmodule
`default_nettype wire
