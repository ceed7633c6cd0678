`default_nettype none
// post_seq: the post-frame engine (reference/lirs/program/isa.py). It runs the program compiled from
// post_frame.lst one instruction at a time, one 16-bit limb per cycle, on a register file of 16-bit
// words: read ports A and B (two copies of the file), one write port.
//
// Pipeline, by the cycle after a slot is issued: 0 issue (register-file and input-port addresses),
// 2 operand limbs, 3-4 the multiplier's registers (the limbs are delayed beside it), 4 the ALU, 5 the
// write (register file, output port or idx). An instruction issues its slots, waits until its last
// write is done (flags final, no read can see a stale limb), then the next one is fetched.
//
// Slots per instruction: ADD SUB AND OR CMP IN OUT: n (limb j of each operand, or its extension);
// IDX: 1; BITLEN: na (limbs from the top), n = 1; SHIFT: 1 to fetch the top limb (and the count) then
// n + 1 (output limb j - 1 from source limbs j - 1 + q and j + q, s = 16 q + r); MUL: per result column
// k the products a_i b_(k-i), then one slot that subtracts the two's complement corrections
// (-[a < 0] b_(k-na) - [b < 0] a_(k-nb)) and writes limb k.
module post_seq #(
    parameter PROG_DEPTH = 512,
    parameter REGS_DEPTH = 1024,
    parameter PW         = 49,                         // instruction word (isa.WORD_W)
    parameter [PROG_DEPTH*PW-1:0] PROG = 0,            // the program, word 0 first
    parameter [REGS_DEPTH*16-1:0] REGS = 0             // the register file's initial image (constants)
) (
    input  wire        clk,
    input  wire        rst,
    output wire [9:0]  in_addr,                        // input ports: data two cycles after the address
    input  wire [15:0] in_data,
    output reg         out_we,                         // output ports
    output reg  [9:0]  out_addr,
    output reg  [15:0] out_data,
    output wire        ev_valid,                       // an event waits for ev_ready
    output wire [2:0]  ev_code,
    input  wire        ev_ready
);
    localparam PCW = $clog2(PROG_DEPTH);
    localparam [3:0] O_ADD = 4'd0, O_SUB = 4'd1, O_AND = 4'd2, O_OR = 4'd3, O_MUL = 4'd4, O_SHIFT = 4'd5,
                     O_BITLEN = 4'd6, O_CMP = 4'd7, O_IN = 4'd8, O_OUT = 4'd9, O_IDX = 4'd10, O_BR = 4'd11,
                     O_CALL = 4'd12, O_RET = 4'd13, O_EV = 4'd14;

    // ---------------------------------------------------------------- program ROM and fetch
    reg  [PCW-1:0] pc, rom_addr;
    wire [PW-1:0]  rom_q;
    sdp_ram #(.DEPTH(PROG_DEPTH), .DW(PW), .INIT(PROG)) u_rom (
        .clk(clk), .we(1'b0), .waddr({PCW{1'b0}}), .wdata({PW{1'b0}}), .raddr(rom_addr), .rdata(rom_q));

    reg  [PW-1:0]  ir;
    wire [3:0]     op  = ir[3:0];
    wire [9:0]     f_d = ir[13:4];
    wire [9:0]     f_a = ir[23:14];
    wire [9:0]     f_b = ir[33:24];
    wire [2:0]     f_n = ir[36:34];                    // n - 1 (BR: the condition)
    wire [2:0]     f_na = ir[39:37];                   // na - 1
    wire [2:0]     f_nb = ir[42:40];                   // nb - 1
    wire           f_sa = ir[43], f_sb = ir[44], f_xd = ir[45], f_xa = ir[46], f_xb = ir[47], f_rs = ir[48];

    localparam [2:0] S_FETCH = 3'd0, S_ISSUE = 3'd1, S_COUNT = 3'd2, S_DRAIN = 3'd3, S_EVENT = 3'd4;
    reg  [2:0]     state;
    reg  [2:0]     wait_n;                             // FETCH: ROM latency; DRAIN: pipeline; COUNT: shift count
    reg  [PCW-1:0] stack [0:3];
    reg  [1:0]     sp;
    reg            fl_n, fl_z;                         // flags of the last ALU instruction
    reg  [9:0]     idx;

    // ---------------------------------------------------------------- slot generation (issue)
    reg  [3:0]     j;                                  // limb, column (MUL), source offset (SHIFT)
    reg  [2:0]     i;                                  // MUL: a's limb in the column
    reg            col;                                // MUL: the column's correction-and-write slot is next
    reg            pre;                                // SHIFT: the count / sign slot is next
    reg  signed [7:0] sq;                              // SHIFT: q = s >> 4 (source limb offset)
    reg  [3:0]     sr;                                 // SHIFT: r = s mod 16
    wire [3:0]     n1  = {1'b0, f_n} + 4'd1;
    wire [3:0]     na1 = {1'b0, f_na} + 4'd1;
    wire [3:0]     nb1 = {1'b0, f_nb} + 4'd1;
    wire [9:0]     xa  = f_xa ? idx : 10'd0;
    wire [9:0]     xb  = f_xb ? idx : 10'd0;
    wire [9:0]     xd  = f_xd ? idx : 10'd0;
    // MUL: first and last a-limb of column j, and whether it holds products at all
    wire [3:0]     i_lo = (j + 4'd1 > nb1) ? j + 4'd1 - nb1 : 4'd0;
    wire [3:0]     i_hi = (j < na1) ? j : na1 - 4'd1;
    wire           i_any = i_lo <= i_hi;
    wire           mcol = col || !i_any;              // MUL: this cycle issues the column's last slot
    // SHIFT: source limb of output slot j; below 0 reads 0, at na or above the extension
    wire signed [7:0] s_src = sq + $signed({4'd0, j});
    wire           s_in = !s_src[7] && s_src < $signed({4'd0, na1});

    // the slot issued this cycle
    reg            t_v, t_ra, t_rb, t_wr, t_wo, t_wi, t_res, t_last, t_first, t_ea, t_eb, t_ta, t_tb;
    reg            t_prod, t_col, t_ca, t_cb, t_pre, t_zero, t_r0;
    reg  [9:0]     t_addr, t_ra_a, t_rb_a;
    reg  [3:0]     t_src;                              // BITLEN: the limb's index
    always @* begin
        {t_v, t_ra, t_rb, t_wr, t_wo, t_wi, t_res, t_last, t_first, t_ea, t_eb, t_ta, t_tb} = 13'd0;
        {t_prod, t_col, t_ca, t_cb, t_pre, t_zero, t_r0} = 7'd0;
        t_addr = f_d + xd + {6'd0, j};
        t_ra_a = f_a + xa + {6'd0, j};
        t_rb_a = f_b + xb + {6'd0, j};
        t_src  = j;
        if (state == S_ISSUE && op != O_BR && op != O_CALL && op != O_RET && op != O_EV) begin
            t_v     = 1'b1;
            t_first = (j == 4'd0);
            case (op)
                O_MUL: begin
                    if (!mcol) begin                   // product a_i b_(j-i)
                        t_prod = 1'b1;
                        t_ra   = 1'b1;
                        t_rb   = 1'b1;
                        t_ra_a = f_a + xa + {7'd0, i};
                        t_rb_a = f_b + xb + {6'd0, j} - {7'd0, i};
                        t_ta   = ({1'b0, i} == na1 - 4'd1);
                        t_tb   = (j - {1'b0, i} == nb1 - 4'd1);
                    end else begin                     // corrections and limb j of the product
                        t_col  = 1'b1;
                        t_ca   = f_sb && j >= nb1 && j - nb1 < na1;
                        t_cb   = f_sa && j >= na1 && j - na1 < nb1;
                        t_ra   = t_ca;
                        t_rb   = t_cb;
                        t_ra_a = f_a + xa + {6'd0, j - nb1};
                        t_rb_a = f_b + xb + {6'd0, j - na1};
                        t_wr   = 1'b1;
                        t_res  = 1'b1;
                        t_r0   = (j == 4'd0);
                        t_last = (j == n1 - 4'd1);
                    end
                end
                O_SHIFT: begin
                    if (pre) begin                     // the top limb (sign) and the count
                        t_pre  = 1'b1;
                        t_ra   = 1'b1;
                        t_rb   = f_rs;
                        t_ra_a = f_a + xa + {6'd0, na1 - 4'd1};
                        t_rb_a = f_b + xb;
                    end else begin
                        t_ra   = s_in;
                        t_ra_a = f_a + xa + {{2{s_src[7]}}, s_src};
                        t_zero = s_src[7];
                        t_ea   = !s_src[7] && !s_in;
                        t_wr   = (j != 4'd0);
                        t_res  = (j != 4'd0);
                        t_r0   = (j == 4'd1);
                        t_last = (j == n1);
                        t_addr = f_d + xd + {6'd0, j} - 10'd1;
                    end
                end
                O_BITLEN: begin                        // limbs from the top
                    t_src  = na1 - 4'd1 - j;
                    t_ra   = 1'b1;
                    t_ra_a = f_a + xa + {6'd0, t_src};
                    t_last = (j == na1 - 4'd1);
                    t_wr   = t_last;
                    t_res  = t_last;
                    t_r0   = t_last;
                    t_addr = f_d + xd;
                end
                O_IDX: begin
                    t_ra = 1'b1;
                    t_wi = 1'b1;
                end
                O_IN: begin
                    t_wr   = 1'b1;
                    t_last = (j == n1 - 4'd1);
                end
                default: begin                         // ADD SUB AND OR CMP OUT: limb j
                    t_ra   = j < na1;
                    t_rb   = j < nb1 && op != O_OUT;
                    t_ea   = j >= na1;
                    t_eb   = j >= nb1;
                    t_ta   = (j == na1 - 4'd1);
                    t_tb   = (j == nb1 - 4'd1);
                    t_wr   = (op != O_CMP) && (op != O_OUT);
                    t_wo   = (op == O_OUT);
                    t_res  = (op != O_OUT);
                    t_r0   = (j == 4'd0);
                    t_last = (j == n1 - 4'd1);
                end
            endcase
        end
    end
    // the slot generator's last slot of the instruction
    wire issue_done = (op == O_MUL) ? (mcol && j == n1 - 4'd1) :
                      (op == O_SHIFT) ? (!pre && j == n1) :
                      (op == O_BITLEN) ? (j == na1 - 4'd1) :
                      (op == O_IDX) ? 1'b1 : (j == n1 - 4'd1);

    // ---------------------------------------------------------------- register file
    reg            w_we;
    reg  [9:0]     w_addr;
    reg  [15:0]    w_data;
    wire [15:0]    rd_a, rd_b;
    sdp_ram #(.DEPTH(REGS_DEPTH), .DW(16), .INIT(REGS)) u_ra (
        .clk(clk), .we(w_we), .waddr(w_addr[$clog2(REGS_DEPTH)-1:0]), .wdata(w_data),
        .raddr(t_ra_a[$clog2(REGS_DEPTH)-1:0]), .rdata(rd_a));
    sdp_ram #(.DEPTH(REGS_DEPTH), .DW(16), .INIT(REGS)) u_rb (
        .clk(clk), .we(w_we), .waddr(w_addr[$clog2(REGS_DEPTH)-1:0]), .wdata(w_data),
        .raddr(t_rb_a[$clog2(REGS_DEPTH)-1:0]), .rdata(rd_b));
    assign in_addr = f_a + {6'd0, j};

    // ---------------------------------------------------------------- the slot's pipeline
    localparam TW = 20 + 10 + 4;
    wire [TW-1:0] t_in = {t_v, t_ra, t_rb, t_wr, t_wo, t_wi, t_res, t_last, t_first, t_ea, t_eb, t_ta, t_tb,
                          t_prod, t_col, t_ca, t_cb, t_pre, t_zero, t_r0, t_addr, t_src};
    reg  [TW-1:0] tg1, tg2, tg3, tg4;
    reg  [15:0]   a3, a4, b3, b4;                      // operand limbs beside the multiplier
    wire [31:0]   prod;
    mult16 u_mul (.clk(clk), .a(rd_a), .b(rd_b), .p(prod));
    always @(posedge clk) begin
        tg1 <= rst ? {TW{1'b0}} : t_in;
        tg2 <= rst ? {TW{1'b0}} : tg1;
        tg3 <= rst ? {TW{1'b0}} : tg2;
        tg4 <= rst ? {TW{1'b0}} : tg3;
        a3  <= (op == O_IN) ? in_data : rd_a;
        b3  <= rd_b;
        a4  <= a3;
        b4  <= b3;
    end
    wire        x_v, x_ra, x_rb, x_wr, x_wo, x_wi, x_res, x_last, x_first, x_ea, x_eb, x_ta, x_tb;
    wire        x_prod, x_col, x_ca, x_cb, x_pre, x_zero, x_r0;
    wire [9:0]  x_addr;
    wire [3:0]  x_src;
    assign {x_v, x_ra, x_rb, x_wr, x_wo, x_wi, x_res, x_last, x_first, x_ea, x_eb, x_ta, x_tb,
            x_prod, x_col, x_ca, x_cb, x_pre, x_zero, x_r0, x_addr, x_src} = tg4;

    // ---------------------------------------------------------------- ALU (cycle 4)
    reg               sign_a, sign_b, carry, found, zacc;
    reg  signed [39:0] acc;
    reg  [15:0]       prev;
    reg  [7:0]        blen;
    wire [15:0]       ext_a = {16{f_sa & sign_a}};
    wire [15:0]       va = x_zero ? 16'd0 : x_ea ? ext_a : a4;
    wire [15:0]       vb = x_eb ? {16{f_sb & sign_b}} : b4;
    wire              sub = (op == O_SUB) || (op == O_CMP);
    wire [16:0]       sum = {1'b0, va} + {1'b0, sub ? ~vb : vb} + {16'd0, x_first ? sub : carry};
    wire signed [39:0] acc_p = acc + {8'd0, prod};
    wire signed [39:0] acc_c = acc - {24'd0, (x_cb && sign_a) ? b4 : 16'd0} - {24'd0, (x_ca && sign_b) ? a4 : 16'd0};
    wire [31:0]       sh2 = {va, prev} >> sr;
    reg  [4:0]        bl16;
    integer           bi;
    always @* begin
        bl16 = 5'd0;
        for (bi = 0; bi < 16; bi = bi + 1)
            if (a4[bi]) bl16 = bi[4:0] + 5'd1;
    end
    // BITLEN: the top nonzero limb seen so far gives bitlen = 16 src + bitlen16(limb)
    wire              b_hit = (a4 != 16'd0) && (x_first || !found);
    wire [7:0]        b_val = b_hit ? {x_src, 4'd0} + {3'd0, bl16} : x_first ? 8'd0 : blen;
    reg  [15:0]       res;
    always @* begin
        case (op)
            O_MUL:    res = acc_c[15:0];
            O_SHIFT:  res = sh2[15:0];
            O_BITLEN: res = {8'd0, b_val};
            O_AND:    res = va & vb;
            O_OR:     res = va | vb;
            O_OUT:    res = va;
            O_ADD, O_SUB, O_CMP: res = sum[15:0];
            default:  res = a4;                        // IN
        endcase
    end
    wire              z_now = (x_r0 || zacc) && res == 16'd0;
    always @(posedge clk) begin
        if (x_v) begin
            if (x_ta || x_pre) sign_a <= a4[15];
            if (x_tb) sign_b <= b4[15];
            carry <= sum[16];
            if (x_prod) acc <= acc_p;
            if (x_col) acc <= acc_c >>> 16;
            prev  <= x_pre ? 16'd0 : va;
            found <= x_first ? (a4 != 16'd0) : found || (a4 != 16'd0);
            blen  <= b_val;
            if (x_res) zacc <= z_now;
            if (x_res && x_last) begin
                fl_n <= res[15];
                fl_z <= z_now;
            end
        end
        if (state == S_FETCH) acc <= 40'sd0;
        w_we     <= x_v && x_wr && !rst;
        w_addr   <= x_addr;
        w_data   <= res;
        out_we   <= x_v && x_wo && !rst;
        out_addr <= x_addr;
        out_data <= res;
        if (x_v && x_wi) idx <= a4[9:0];
    end

    // ---------------------------------------------------------------- sequencer
    wire [2:0] cond = f_n;
    wire       take = (cond == 3'd0) || (cond == 3'd1 && fl_n) || (cond == 3'd2 && !fl_n) ||
                      (cond == 3'd3 && fl_z) || (cond == 3'd4 && !fl_z) || (cond == 3'd5 && (fl_n || fl_z)) ||
                      (cond == 3'd6 && !fl_n && !fl_z);
    assign ev_valid = (state == S_EVENT);
    assign ev_code  = f_a[2:0];

    task fetch(input [PCW-1:0] target);
        begin
            pc       <= target;
            rom_addr <= target;
            wait_n   <= 3'd3;
            state    <= S_FETCH;
        end
    endtask

    always @(posedge clk) begin
        if (rst) begin
            sp <= 2'd0;
            fetch({PCW{1'b0}});
        end else begin
            case (state)
                S_FETCH: if (wait_n != 3'd0) wait_n <= wait_n - 3'd1;
                else begin
                    ir <= rom_q;
                    j  <= 4'd0;
                    i  <= 3'd0;
                    state <= S_ISSUE;
                end
                S_ISSUE: begin
                    j <= j + 4'd1;
                    case (op)
                        O_BR: begin
                            j <= 4'd0;
                            fetch(take ? f_d[PCW-1:0] : pc + 1'b1);
                        end
                        O_CALL: begin
                            stack[sp] <= pc + 1'b1;
                            sp <= sp + 2'd1;
                            j <= 4'd0;
                            fetch(f_d[PCW-1:0]);
                        end
                        O_RET: begin
                            sp <= sp - 2'd1;
                            j <= 4'd0;
                            fetch(stack[sp - 2'd1]);
                        end
                        O_EV: begin
                            j <= 4'd0;
                            state <= S_EVENT;
                        end
                        O_MUL: begin
                            j <= j;
                            if (!mcol && {1'b0, i} < i_hi) i <= i + 3'd1;
                            else if (!mcol) col <= 1'b1;
                            else begin                     // next column, from its first a-limb
                                col <= 1'b0;
                                j <= j + 4'd1;
                                i <= (j + 4'd2 > nb1) ? (j[2:0] + 3'd2 - nb1[2:0]) : 3'd0;
                            end
                        end
                        O_SHIFT: if (pre) begin
                            pre <= 1'b0;
                            j <= 4'd0;
                            if (f_rs) begin                // the count arrives with the slot's data
                                wait_n <= 3'd2;
                                state  <= S_COUNT;
                            end
                        end
                        default: ;
                    endcase
                    if (issue_done && op != O_BR && op != O_CALL && op != O_RET && op != O_EV &&
                        !(op == O_SHIFT && pre)) begin
                        wait_n <= 3'd5;
                        state  <= S_DRAIN;
                    end
                end
                S_COUNT: if (wait_n != 3'd0) wait_n <= wait_n - 3'd1;
                else begin
                    sq <= $signed(rd_b[11:4]);
                    sr <= rd_b[3:0];
                    state <= S_ISSUE;
                end
                S_DRAIN: if (wait_n != 3'd0) wait_n <= wait_n - 3'd1;
                else fetch(pc + 1'b1);
                default: if (ev_ready) fetch(pc + 1'b1);            // S_EVENT
            endcase
            if (state == S_FETCH && wait_n == 3'd0) begin
                // per-instruction slot state from the fetched word
                pre <= (rom_q[3:0] == O_SHIFT);
                col <= 1'b0;
                sq  <= $signed({{2{rom_q[33]}}, rom_q[33:28]});
                sr  <= rom_q[27:24];
                i   <= 3'd0;
            end
        end
    end
    wire unused = &{1'b0, x_ra, x_rb, sh2[31:16]};
endmodule
`default_nettype wire
