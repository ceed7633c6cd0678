// SPDX-License-Identifier: Apache-2.0
`default_nettype none
`include "lirs_layout.vh"
// AXI4-Lite register file (SPEC 6.1). Registers are decoded by 32-bit word (address bits [1:0] and
// the byte strobes select bytes); rw registers keep only their width; the streaming stage latches
// them at each SOF. Reads of unmapped offsets return 0, writes there are ignored; every response is
// OKAY. A write is taken when address and data are both valid.
module lirs_regs #(
    parameter MAX_W    = 2048,
    parameter MAX_H    = 2048,
    parameter MAX_RUNS = 4096,
    parameter N_LINES  = 2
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
    output wire [23:0] cfg_alpha,
    output wire [7:0]  cfg_iter_limit,
    output wire [16:0] cfg_eq_thr,
    output wire [16:0] cfg_cs_thr,
    output wire [16:0] cfg_iso_thr,
    output wire [31:0] cfg_min_area,
    output wire [23:0] cfg_ref_angle,
    input  wire [31:0] frames,
    input  wire [31:0] dropped,
    input  wire        in_frame,
    input  wire        busy
);
`include "lirs_widths.vh"
    localparam VERSION = `LIRS_LAYOUT_VERSION;
    localparam [31:0] CONFIG = {VERSION[7:0], 4'd0, N_LINES[3:0], 3'd0, RW[4:0], YW[3:0], XW[3:0]};

    function [31:0] mask(input integer width);
        mask = 32'hFFFFFFFF >> (32 - width);
    endfunction
    // The registers in map order: rw ones first (index k of cfg_*), then the read-only words.
    localparam NRW = 10, NREG = 15;
    localparam [8*NREG-1:0] ADDRS = {`LIRS_REG_STATUS, `LIRS_REG_DROPPED, `LIRS_REG_FRAMES, `LIRS_REG_CONFIG,
        `LIRS_REG_ID, `LIRS_REG_REF_ANGLE, `LIRS_REG_MIN_AREA, `LIRS_REG_ISO_THR, `LIRS_REG_CS_THR,
        `LIRS_REG_EQ_THR, `LIRS_REG_ITER_LIMIT, `LIRS_REG_ALPHA, `LIRS_REG_FRAME_H, `LIRS_REG_THRESHOLD,
        `LIRS_REG_CTRL};
    localparam [32*NRW-1:0] RESETS = {`LIRS_REG_REF_ANGLE_RESET, `LIRS_REG_MIN_AREA_RESET,
        `LIRS_REG_ISO_THR_RESET, `LIRS_REG_CS_THR_RESET, `LIRS_REG_EQ_THR_RESET, `LIRS_REG_ITER_LIMIT_RESET,
        `LIRS_REG_ALPHA_RESET, `LIRS_REG_FRAME_H_RESET, `LIRS_REG_THRESHOLD_RESET, `LIRS_REG_CTRL_RESET};
    // rw registers keep only their width (the rest of the word is constant zero)
    localparam [32*NRW-1:0] MASKS = {mask(`LIRS_REG_REF_ANGLE_WIDTH), mask(`LIRS_REG_MIN_AREA_WIDTH),
        mask(`LIRS_REG_ISO_THR_WIDTH), mask(`LIRS_REG_CS_THR_WIDTH), mask(`LIRS_REG_EQ_THR_WIDTH),
        mask(`LIRS_REG_ITER_LIMIT_WIDTH), mask(`LIRS_REG_ALPHA_WIDTH), mask(`LIRS_REG_FRAME_H_WIDTH),
        mask(`LIRS_REG_THRESHOLD_WIDTH), mask(`LIRS_REG_CTRL_WIDTH)};
    function [NREG-1:0] decode(input [7:0] addr);   // one-hot register of a word address, or none
        integer i;
        for (i = 0; i < NREG; i = i + 1) decode[i] = (addr == ADDRS[8 * i +: 8]);
    endfunction

    // A write is taken when address and data are both valid, applied in the next cycle from flip-flops
    // (the decoded address and the byte strobes are the enables: no wide decode before them) and
    // answered in the same cycle. The next write is taken once the response is.
    reg        w_go;
    reg [NRW-1:0]  w_sel;
    reg [3:0]  w_strb;
    reg [31:0] w_data;
    wire [NREG-1:0] w_hit = decode({s_axil_awaddr[7:2], 2'b00});
    wire       wr = s_axil_awvalid & s_axil_wvalid & ~s_axil_bvalid & ~w_go;
    wire       unused = &{1'b0, s_axil_awaddr[1:0], s_axil_araddr[1:0], w_hit[NREG-1:NRW]};
    assign s_axil_awready = wr;
    assign s_axil_wready  = wr;
    assign s_axil_bresp   = 2'b00;
    always @(posedge clk) begin
        if (rst) begin
            w_go          <= 1'b0;
            s_axil_bvalid <= 1'b0;
        end else begin
            w_go <= wr;
            if (w_go) s_axil_bvalid <= 1'b1;
            else if (s_axil_bready) s_axil_bvalid <= 1'b0;
        end
        w_sel  <= w_hit[NRW-1:0];
        w_strb <= s_axil_wstrb;
        w_data <= s_axil_wdata;
    end

    reg [32*NRW-1:0] rw;
    genvar k, b;
    generate
        for (k = 0; k < NRW; k = k + 1) begin : rw_reg
            for (b = 0; b < 4; b = b + 1) begin : lane
                always @(posedge clk)
                    if (rst) rw[32 * k + 8 * b +: 8] <= RESETS[32 * k + 8 * b +: 8];
                    else if (w_go && w_sel[k] && w_strb[b])
                        rw[32 * k + 8 * b +: 8] <= w_data[8 * b +: 8] & MASKS[32 * k + 8 * b +: 8];
            end
        end
    endgenerate
    assign cfg_ctrl       = rw[32 * 0 +: `LIRS_REG_CTRL_WIDTH];
    assign cfg_threshold  = rw[32 * 1 +: `LIRS_REG_THRESHOLD_WIDTH];
    assign cfg_frame_h    = rw[32 * 2 +: `LIRS_REG_FRAME_H_WIDTH];
    assign cfg_alpha      = rw[32 * 3 +: `LIRS_REG_ALPHA_WIDTH];
    assign cfg_iter_limit = rw[32 * 4 +: `LIRS_REG_ITER_LIMIT_WIDTH];
    assign cfg_eq_thr     = rw[32 * 5 +: `LIRS_REG_EQ_THR_WIDTH];
    assign cfg_cs_thr     = rw[32 * 6 +: `LIRS_REG_CS_THR_WIDTH];
    assign cfg_iso_thr    = rw[32 * 7 +: `LIRS_REG_ISO_THR_WIDTH];
    assign cfg_min_area   = rw[32 * 8 +: `LIRS_REG_MIN_AREA_WIDTH];
    assign cfg_ref_angle  = rw[32 * 9 +: `LIRS_REG_REF_ANGLE_WIDTH];

    // A read: the address is decoded into flip-flops with the handshake, the word is an AND-OR of the
    // registers under that one-hot select, registered in the next cycle with rvalid.
    wire [32*NREG-1:0] words = {30'd0, busy, in_frame, dropped, frames, CONFIG, `LIRS_REG_ID_RESET, rw};
    reg                r_go;
    reg [NREG-1:0]     r_sel;
    reg [31:0]         rword;
    integer            i;
    always @* begin
        rword = 32'd0;
        for (i = 0; i < NREG; i = i + 1) rword = rword | (words[32 * i +: 32] & {32{r_sel[i]}});
    end
    assign s_axil_arready = ~s_axil_rvalid & ~r_go;
    assign s_axil_rresp   = 2'b00;
    always @(posedge clk) begin
        if (rst) begin
            r_go          <= 1'b0;
            s_axil_rvalid <= 1'b0;
        end else begin
            r_go <= s_axil_arvalid & s_axil_arready;
            if (r_go) s_axil_rvalid <= 1'b1;
            else if (s_axil_rready) s_axil_rvalid <= 1'b0;
        end
        if (s_axil_arvalid & s_axil_arready) r_sel <= decode({s_axil_araddr[7:2], 2'b00});
        if (r_go) s_axil_rdata <= rword;
    end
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
            assert($stable({cfg_ctrl, cfg_threshold, cfg_frame_h, cfg_alpha, cfg_iter_limit, cfg_eq_thr,
                            cfg_cs_thr, cfg_iso_thr, cfg_min_area, cfg_ref_angle}));
    end
    // a full-word write to THRESHOLD sets its low 8 bits
    reg f_past2 = 1'b0;
    always @(posedge clk) f_past2 <= f_past;
    always @(posedge clk) if (f_past2 && !$past(rst, 2) && !$past(rst) && $past(s_axil_awvalid && s_axil_awready, 2)
                              && $past(s_axil_awaddr[7:2], 2) == `LIRS_REG_THRESHOLD >> 2 && $past(s_axil_wstrb, 2) == 4'hF)
        assert(cfg_threshold == $past(s_axil_wdata[7:0], 2));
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
