// SPDX-License-Identifier: Apache-2.0
`default_nettype none
`include "lirs_layout.vh"
// AXI4-Lite register file (SPEC 6.1). Registers are decoded by 32-bit word (address bits [1:0] and
// the byte strobes select bytes); rw registers keep only their width. Reads of unmapped offsets
// return 0, writes there are ignored; every response is OKAY. A write is taken when address and data
// are both valid.
//
// The registers are latched at each SOF: CTRL, THRESHOLD and FRAME_H by frame_ctrl; the post-frame
// ones (ALPHA .. MIN_BLOB, then the REMC matrix in builds with REMC) into the page of the SOF's
// line-table bank, a block RAM the post-frame stage reads (page_*: 16-bit halves at {bank, word address, half}, data two cycles after the
// address). A page is copied through the read multiplexer, one half a cycle, after the SOF; until it
// is complete, page_busy holds the bank's descriptor back and AXI requests wait. A write taken in the
// SOF's cycle or the one before applies after the page is copied, as a latch in the SOF's cycle would.
module lirs_regs #(
    parameter MAX_W    = 2048,
    parameter MAX_H    = 2048,
    parameter MAX_RUNS = 4096,
    parameter N_LINES  = 2,
    parameter MAX_PARTS = 16,
    parameter REMC     = 0                  // 1: the REMC matrix registers (SPEC 4.10)
) (
    input  wire        clk,
    input  wire        rst,
    input  wire [7:0]  s_axil_awaddr,
    input  wire        s_axil_awvalid,
    output wire        s_axil_awready,
    input  wire [31:0] s_axil_wdata,
    input  wire [3:0]  s_axil_wstrb,
    input  wire        s_axil_wvalid,
    output wire        s_axil_wready,
    output wire [1:0]  s_axil_bresp,
    output reg         s_axil_bvalid,
    input  wire        s_axil_bready,
    input  wire [7:0]  s_axil_araddr,
    input  wire        s_axil_arvalid,
    output wire        s_axil_arready,
    output reg  [31:0] s_axil_rdata,
    output wire [1:0]  s_axil_rresp,
    output reg         s_axil_rvalid,
    input  wire        s_axil_rready,
    output wire [0:0]  cfg_ctrl,
    output wire [7:0]  cfg_threshold,
    output wire [15:0] cfg_frame_h,
    input  wire        sof,              // a SOF beat is accepted ...
    input  wire        sof_bank,         // ... into this line-table bank
    output wire [1:0]  page_busy,        // per bank: its page is not yet copied
    input  wire        page_bank,
    input  wire [5:0]  page_addr,        // {word address, half}
    output wire [15:0] page_data,
    input  wire [31:0] frames,
    input  wire [31:0] dropped,
    input  wire        in_frame,
    input  wire        busy
);
`include "lirs_widths.vh"
    localparam VERSION = `LIRS_LAYOUT_VERSION;
    localparam [31:0] CONFIG = {VERSION[7:0], 4'd0, N_LINES[3:0], 3'd0, RW[4:0], YW[3:0], XW[3:0]};
    localparam [31:0] CAPACITY = {MAX_RUNS[15:0], 7'd0, REMC[0], MAX_PARTS[7:0]};

    function [31:0] mask(input integer width);
        mask = 32'hFFFFFFFF >> (32 - width);
    endfunction
    // The registers in map order: rw ones first (index k of cfg_*), then the read-only words.
    // With REMC, the correction matrix follows MIN_BLOB among the rw ones (and in the page).
    localparam NRW = 11 + 8 * REMC, NREG = NRW + 6;
    localparam [8*6-1:0]  RO_ADDRS = {`LIRS_REG_CAPACITY, `LIRS_REG_STATUS, `LIRS_REG_DROPPED, `LIRS_REG_FRAMES,
        `LIRS_REG_CONFIG, `LIRS_REG_ID};
    localparam [8*19-1:0] RW_ADDRS = {`LIRS_REG_REMC_A32, `LIRS_REG_REMC_A31, `LIRS_REG_REMC_A23, `LIRS_REG_REMC_A22, `LIRS_REG_REMC_A21, `LIRS_REG_REMC_A13, `LIRS_REG_REMC_A12, `LIRS_REG_REMC_A11,
        `LIRS_REG_MIN_BLOB, `LIRS_REG_REF_ANGLE, `LIRS_REG_MIN_AREA, `LIRS_REG_ISO_THR, `LIRS_REG_CS_THR,
        `LIRS_REG_EQ_THR, `LIRS_REG_ITER_LIMIT, `LIRS_REG_ALPHA, `LIRS_REG_FRAME_H, `LIRS_REG_THRESHOLD, `LIRS_REG_CTRL};
    localparam [32*19-1:0] RW_RESETS = {`LIRS_REG_REMC_A32_RESET, `LIRS_REG_REMC_A31_RESET, `LIRS_REG_REMC_A23_RESET, `LIRS_REG_REMC_A22_RESET, `LIRS_REG_REMC_A21_RESET, `LIRS_REG_REMC_A13_RESET, `LIRS_REG_REMC_A12_RESET, `LIRS_REG_REMC_A11_RESET,
        `LIRS_REG_MIN_BLOB_RESET, `LIRS_REG_REF_ANGLE_RESET, `LIRS_REG_MIN_AREA_RESET,
        `LIRS_REG_ISO_THR_RESET, `LIRS_REG_CS_THR_RESET, `LIRS_REG_EQ_THR_RESET, `LIRS_REG_ITER_LIMIT_RESET,
        `LIRS_REG_ALPHA_RESET, `LIRS_REG_FRAME_H_RESET, `LIRS_REG_THRESHOLD_RESET, `LIRS_REG_CTRL_RESET};
    // rw registers keep only their width (the rest of the word is constant zero)
    localparam [32*19-1:0] RW_MASKS = {mask(`LIRS_REG_REMC_A32_WIDTH), mask(`LIRS_REG_REMC_A31_WIDTH), mask(`LIRS_REG_REMC_A23_WIDTH), mask(`LIRS_REG_REMC_A22_WIDTH), mask(`LIRS_REG_REMC_A21_WIDTH), mask(`LIRS_REG_REMC_A13_WIDTH), mask(`LIRS_REG_REMC_A12_WIDTH), mask(`LIRS_REG_REMC_A11_WIDTH),
        mask(`LIRS_REG_MIN_BLOB_WIDTH), mask(`LIRS_REG_REF_ANGLE_WIDTH), mask(`LIRS_REG_MIN_AREA_WIDTH),
        mask(`LIRS_REG_ISO_THR_WIDTH), mask(`LIRS_REG_CS_THR_WIDTH), mask(`LIRS_REG_EQ_THR_WIDTH),
        mask(`LIRS_REG_ITER_LIMIT_WIDTH), mask(`LIRS_REG_ALPHA_WIDTH), mask(`LIRS_REG_FRAME_H_WIDTH),
        mask(`LIRS_REG_THRESHOLD_WIDTH), mask(`LIRS_REG_CTRL_WIDTH)};
    function [8*NREG-1:0] addr_map(input integer n);   // the build's registers: its rw ones, then the ro
        integer i;
        for (i = 0; i < n; i = i + 1)
            addr_map[8 * i +: 8] = (i < NRW) ? RW_ADDRS[8 * i +: 8] : RO_ADDRS[8 * (i - NRW) +: 8];
    endfunction
    localparam [8*NREG-1:0] ADDRS  = addr_map(NREG);
    localparam [32*NRW-1:0] RESETS = RW_RESETS[32*NRW-1:0];
    localparam [32*NRW-1:0] MASKS  = RW_MASKS[32*NRW-1:0];
    function [NREG-1:0] decode(input [7:0] addr);   // one-hot register of a word address, or none
        integer i;
        for (i = 0; i < NREG; i = i + 1) decode[i] = (addr == ADDRS[8 * i +: 8]);
    endfunction

    // A write is taken when address and data are both valid, applied from flip-flops (the decoded
    // address and the byte strobes are the enables: no wide decode before them) in the next cycle, or
    // once the pages of the SOFs before it are copied (w_pre), and answered as it applies. The next
    // write is taken once the response is, and no request is taken while a page waits.
    reg        w_go;                     // a write taken and not yet applied
    reg [1:0]  w_pre;                    // banks whose page copy comes before it
    reg [NRW-1:0]  w_sel;
    reg [3:0]  w_strb;
    reg [31:0] w_data;
    reg [1:0]  need;                     // per bank: its page waits for the copy, or is being copied
    reg [1:0]  done;                     // per bank: its copy ended in the last cycle
    reg        w_first;                  // w_go's first cycle
    wire [1:0] sofs  = {sof & sof_bank, sof & ~sof_bank};
    wire [1:0] pre   = (w_first ? need | sofs : w_pre) & ~done;   // a SOF in its first cycle comes before
    wire       apply = w_go & (pre == 2'b00);
    wire [NREG-1:0] w_hit = decode({s_axil_awaddr[7:2], 2'b00});
    wire       wr = s_axil_awvalid & s_axil_wvalid & ~s_axil_bvalid & ~w_go & (need == 2'b00);
    wire       unused = &{1'b0, s_axil_awaddr[1:0], s_axil_araddr[1:0], w_hit[NREG-1:NRW]};
    assign s_axil_awready = wr;
    assign s_axil_wready  = wr;
    assign s_axil_bresp   = 2'b00;
    always @(posedge clk) begin
        if (rst) begin
            w_go          <= 1'b0;
            w_first       <= 1'b0;
            s_axil_bvalid <= 1'b0;
        end else begin
            w_go    <= wr | (w_go & ~apply);
            w_first <= wr;
            if (apply) s_axil_bvalid <= 1'b1;
            else if (s_axil_bready) s_axil_bvalid <= 1'b0;
        end
        w_pre <= pre;
        if (wr) begin
            w_sel  <= w_hit[NRW-1:0];
            w_strb <= s_axil_wstrb;
            w_data <= s_axil_wdata;
        end
    end

    reg [32*NRW-1:0] rw;
    genvar k, b;
    generate
        for (k = 0; k < NRW; k = k + 1) begin : rw_reg
            for (b = 0; b < 4; b = b + 1) begin : lane
                always @(posedge clk)
                    if (rst) rw[32 * k + 8 * b +: 8] <= RESETS[32 * k + 8 * b +: 8];
                    else if (apply && w_sel[k] && w_strb[b])
                        rw[32 * k + 8 * b +: 8] <= w_data[8 * b +: 8] & MASKS[32 * k + 8 * b +: 8];
            end
        end
    endgenerate
    assign cfg_ctrl       = rw[32 * 0 +: `LIRS_REG_CTRL_WIDTH];
    assign cfg_threshold  = rw[32 * 1 +: `LIRS_REG_THRESHOLD_WIDTH];
    assign cfg_frame_h    = rw[32 * 2 +: `LIRS_REG_FRAME_H_WIDTH];

    // A read: the address is decoded into flip-flops with the handshake, the word is an AND-OR of the
    // registers under that one-hot select, registered in the next cycle with rvalid. A page copy
    // drives the same select.
    wire [32*NREG-1:0] words = {CAPACITY, 30'd0, busy, in_frame, dropped, frames, CONFIG, `LIRS_REG_ID_RESET, rw};
    reg                r_go;
    reg [NREG-1:0]     r_sel;
    reg [31:0]         rword;
    integer            i;
    always @* begin
        rword = 32'd0;
        for (i = 0; i < NREG; i = i + 1) rword = rword | (words[32 * i +: 32] & {32{r_sel[i]}});
    end
    assign s_axil_arready = ~s_axil_rvalid & ~r_go & (need == 2'b00);
    assign s_axil_rresp   = 2'b00;

    // Page copies, oldest SOF first (banks alternate): register c_k, half c_h, a cycle each, from the
    // cycle after c_go. A write that comes before the page applies by then: once the pages before
    // it are copied, at the latest in the cycle c_go. A read in flight keeps its select for the cycle
    // of its data.
    localparam P_FIRST = 3, P_LAST = NRW - 1;            // ALPHA .. MIN_BLOB (.. REMC_A32)
    localparam [NREG-1:0] SEL_FIRST = 1 << P_FIRST;
    reg        c_on, c_bank, c_h, last_sof;
    reg [4:0]  c_k;
    wire       c_old  = need[~last_sof] ? ~last_sof : last_sof;   // the bank of the oldest waiting page
    wire       c_go   = ~c_on & (need != 2'b00);
    wire       c_end  = c_on & c_h & (c_k == P_LAST[4:0]);
    always @(posedge clk) begin
        if (rst) begin
            r_go          <= 1'b0;
            s_axil_rvalid <= 1'b0;
            need          <= 2'b00;
            done          <= 2'b00;
            c_on          <= 1'b0;
            last_sof      <= 1'b0;
        end else begin
            r_go <= s_axil_arvalid & s_axil_arready;
            if (r_go) s_axil_rvalid <= 1'b1;
            else if (s_axil_rready) s_axil_rvalid <= 1'b0;
            need <= (need | sofs) & ~({1'b0, c_end} << c_bank);
            done <= {1'b0, c_end} << c_bank;
            if (sof) last_sof <= sof_bank;
            if (c_go) c_on <= 1'b1;
            else if (c_end) c_on <= 1'b0;
        end
        if (c_go) begin
            c_bank <= c_old;
            c_k    <= P_FIRST[4:0];
            c_h    <= 1'b0;
        end else if (c_on) begin
            c_h <= ~c_h;
            if (c_h) c_k <= c_k + 5'd1;
        end
        if (c_go) r_sel <= SEL_FIRST;
        else if (c_on & c_h) r_sel <= r_sel << 1;
        else if (s_axil_arvalid & s_axil_arready) r_sel <= decode({s_axil_araddr[7:2], 2'b00});
        if (r_go) s_axil_rdata <= rword;
    end
    genvar g;
    generate
        for (g = P_FIRST; g <= P_LAST; g = g + 1) begin : page_word
            if (ADDRS[8 * g +: 8] >= 8'h80) begin : g_bad_page
`ifndef __ICARUS__
                $error("%m: the register at 0x%02h lies outside the 32 words of a page", ADDRS[8 * g +: 8]);
`endif
                lirs_invalid_parameter u_stop ();
            end
        end
    endgenerate

    // The pages: a register at its word address, written a cycle after its read (registered: the
    // read multiplexer does not reach the block RAM); a page is busy until its last write
    wire [4:0]  c_word = ADDRS[8 * c_k + 2 +: 5];
    reg         p_we;
    reg  [6:0]  p_addr;
    reg  [15:0] p_data;
    reg  [1:0]  p_busy;                 // need | the bank of p_we, as a flip-flop (it gates the descriptor)
    always @(posedge clk) begin
        p_we   <= c_on & ~rst;
        p_addr <= {c_bank, c_word, c_h};
        p_data <= c_h ? rword[31:16] : rword[15:0];
        p_busy <= rst ? 2'b00 : ((need | sofs) & ~({1'b0, c_end} << c_bank)) | ({1'b0, c_on} << c_bank);
    end
    assign page_busy = p_busy;
    sdp_ram #(.DEPTH(128), .DW(16)) u_pages (
        .clk(clk), .we(p_we), .waddr(p_addr), .wdata(p_data), .raddr({page_bank, page_addr}), .rdata(page_data));
`ifdef FORMAL
    // AXI4-Lite slave properties (SymbiYosys, rtl/formal/lirs_regs.sby). As the top of a proof the
    // master is assumed AXI-compliant; inside a larger proof the same rules are checked.
`ifdef F_LIRS_REGS_TOP
`define REGS_ASSUME assume
`else
`define REGS_ASSUME assert
`endif
    reg f_past = 1'b0;
    always @(posedge clk) f_past <= 1'b1;
    always @(*) if (!f_past) `REGS_ASSUME(rst);

    // the master: a request is held, unchanged, until it is taken
    always @(posedge clk) if (f_past && !$past(rst)) begin
        if ($past(s_axil_awvalid && !s_axil_awready)) `REGS_ASSUME(s_axil_awvalid && $stable(s_axil_awaddr));
        if ($past(s_axil_wvalid && !s_axil_wready))
            `REGS_ASSUME(s_axil_wvalid && $stable(s_axil_wdata) && $stable(s_axil_wstrb));
        if ($past(s_axil_arvalid && !s_axil_arready)) `REGS_ASSUME(s_axil_arvalid && $stable(s_axil_araddr));
    end

    // outstanding requests: address (and data) accepted, response not yet taken
    reg [1:0] f_wr_out, f_rd_out;
    always @(posedge clk)
        if (rst) begin
            f_wr_out <= 2'd0;
            f_rd_out <= 2'd0;
        end else begin
            f_wr_out <= f_wr_out + (s_axil_awvalid && s_axil_awready) - (s_axil_bvalid && s_axil_bready);
            f_rd_out <= f_rd_out + (s_axil_arvalid && s_axil_arready) - (s_axil_rvalid && s_axil_rready);
        end
    always @(*) if (f_past && !rst) begin
        // one response per request, none without one, and one request at a time
        assert(f_wr_out == {1'b0, w_go | s_axil_bvalid} && !(w_go && s_axil_bvalid));
        assert(f_rd_out == {1'b0, r_go | s_axil_rvalid} && !(r_go && s_axil_rvalid));
        // address and data of a write are taken together
        assert(s_axil_awready == s_axil_wready);
        assert(!(s_axil_awready && !(s_axil_awvalid && s_axil_wvalid)));
        assert(s_axil_bresp == 2'b00 && s_axil_rresp == 2'b00);
        // rw registers keep only their width
        assert((rw & ~MASKS) == 0);
    end
    always @(posedge clk) if (f_past && !$past(rst) && !rst) begin
        // a response is held, unchanged, until it is taken
        if ($past(s_axil_bvalid && !s_axil_bready)) assert(s_axil_bvalid);
        if ($past(s_axil_rvalid && !s_axil_rready)) assert(s_axil_rvalid && $stable(s_axil_rdata));
        // the configuration changes only by a write, in the cycle after it was taken
        if (!$past(w_go))
            assert($stable(rw));
    end
    // a full-word write to THRESHOLD sets its low 8 bits (when no page copy comes before it)
    reg f_past2 = 1'b0;
    always @(posedge clk) f_past2 <= f_past;
    always @(posedge clk) if (f_past2 && !$past(rst, 2) && !$past(rst) && $past(s_axil_awvalid && s_axil_awready, 2)
                              && $past(s_axil_awaddr[7:2], 2) == `LIRS_REG_THRESHOLD >> 2 && $past(s_axil_wstrb, 2) == 4'hF
                              && $past(need == 2'b00 && !sof))
        assert(cfg_threshold == $past(s_axil_wdata[7:0], 2));

    // Pages. f_ref is the register file with every write applied in the cycle after it was taken (as
    // without pages); each half a page copy writes is f_ref as it was in the cycle of the page's SOF.
    // A SOF comes only into a bank whose page is copied (its frame holds the bank until then).
    reg [32*NRW-1:0] f_ref, f_applied;              // f_applied: rw with the waiting write
    reg [32*NRW-1:0] f_page [0:1];
    integer          fk, fb;
    always @* begin
        f_applied = rw;
        for (fk = 0; fk < NRW; fk = fk + 1)
            for (fb = 0; fb < 4; fb = fb + 1)
                if (w_sel[fk] && w_strb[fb])
                    f_applied[32 * fk + 8 * fb +: 8] = w_data[8 * fb +: 8] & MASKS[32 * fk + 8 * fb +: 8];
    end
    always @(posedge clk)
        if (rst) f_ref <= RESETS;
        else if (w_first) f_ref <= f_applied;
    always @(posedge clk) if (sof) f_page[sof_bank] <= f_ref;
    always @(*) if (f_past && !rst) begin
        `REGS_ASSUME(!(sof && need[sof_bank]));
        assert((w_go && !w_first ? f_applied : rw) == f_ref);
        assert(!w_first || w_go);
        assert((!w_go || $onehot0(w_sel)) && (!r_go || $onehot0(r_sel)));
        if (w_go) assert((pre & ~(need | sofs)) == 2'b00);  // a write waits only for pages to copy
        assert((done & need) == 2'b00);
        // pages are copied oldest first, and a write waits for a prefix of them
        if (need == 2'b01 || need == 2'b10) assert(need[last_sof]);
        if (c_on && need == 2'b11) assert(last_sof == ~c_bank);
        if (w_go && need == 2'b11 && pre[last_sof]) assert(pre[~last_sof]);
        // a waiting page is what the registers are, or will be once a write before it applies
        for (fb = 0; fb < 2; fb = fb + 1)
            if (need[fb]) assert(((w_go && !pre[fb]) ? f_applied : rw) == f_page[fb]);
        assert(p_busy == (need | ({1'b0, p_we} << p_addr[6])));
        if (c_on) begin
            assert(c_k >= P_FIRST[4:0] && c_k <= P_LAST[4:0] && need[c_bank] && r_sel == 1 << c_k);
            assert(rw == f_page[c_bank] && (!w_go || pre[c_bank]));
            assert((c_h ? rword[31:16] : rword[15:0]) == f_page[c_bank][32 * c_k + 16 * c_h +: 16]);
        end
    end
    // a read returns the register addressed: a read of THRESHOLD gives cfg_threshold as it was in the cycle after the address
    always @(posedge clk) if (f_past2 && !$past(rst, 2) && !$past(rst) && $past(s_axil_arvalid && s_axil_arready, 2)
                              && $past(s_axil_araddr[7:2], 2) == `LIRS_REG_THRESHOLD >> 2)
        assert(s_axil_rdata == {24'd0, $past(cfg_threshold)});
    always @(posedge clk) if (f_past && !rst) begin
        // full rate: one write and one read every third cycle
        cover(s_axil_bvalid && s_axil_bready && $past(s_axil_bvalid && s_axil_bready, 3)
              && s_axil_rvalid && s_axil_rready && $past(s_axil_rvalid && s_axil_rready, 3));
    end
`undef REGS_ASSUME
`endif
endmodule
`default_nettype wire
