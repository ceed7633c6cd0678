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

    function [31:0] merge(input [31:0] old, input [31:0] data, input [3:0] strb);
        integer i;
        for (i = 0; i < 4; i = i + 1)
            merge[8 * i +: 8] = strb[i] ? data[8 * i +: 8] : old[8 * i +: 8];
    endfunction

    // rw registers, 32 bits of which only the register's width is ever nonzero
    localparam [31:0] M_CTRL       = 32'hFFFFFFFF >> (32 - `LIRS_REG_CTRL_WIDTH);
    localparam [31:0] M_THRESHOLD  = 32'hFFFFFFFF >> (32 - `LIRS_REG_THRESHOLD_WIDTH);
    localparam [31:0] M_FRAME_H    = 32'hFFFFFFFF >> (32 - `LIRS_REG_FRAME_H_WIDTH);
    localparam [31:0] M_ALPHA      = 32'hFFFFFFFF >> (32 - `LIRS_REG_ALPHA_WIDTH);
    localparam [31:0] M_ITER_LIMIT = 32'hFFFFFFFF >> (32 - `LIRS_REG_ITER_LIMIT_WIDTH);
    localparam [31:0] M_EQ_THR     = 32'hFFFFFFFF >> (32 - `LIRS_REG_EQ_THR_WIDTH);
    localparam [31:0] M_CS_THR     = 32'hFFFFFFFF >> (32 - `LIRS_REG_CS_THR_WIDTH);
    localparam [31:0] M_ISO_THR    = 32'hFFFFFFFF >> (32 - `LIRS_REG_ISO_THR_WIDTH);
    localparam [31:0] M_MIN_AREA   = 32'hFFFFFFFF >> (32 - `LIRS_REG_MIN_AREA_WIDTH);
    localparam [31:0] M_REF_ANGLE  = 32'hFFFFFFFF >> (32 - `LIRS_REG_REF_ANGLE_WIDTH);
    reg [31:0] r_ctrl, r_threshold, r_frame_h, r_alpha, r_iter_limit,
               r_eq_thr, r_cs_thr, r_iso_thr, r_min_area, r_ref_angle;

    wire [7:0] waddr = {s_axil_awaddr[7:2], 2'b00};
    wire [7:0] raddr = {s_axil_araddr[7:2], 2'b00};
    wire       unused_byte_addr = &{1'b0, s_axil_awaddr[1:0], s_axil_araddr[1:0]};
    wire       wr = s_axil_awvalid & s_axil_wvalid & ~s_axil_bvalid;
    assign s_axil_awready = wr;
    assign s_axil_wready  = wr;
    assign s_axil_bresp   = 2'b00;

    always @(posedge clk) begin
        if (rst) begin
            s_axil_bvalid <= 1'b0;
            r_ctrl       <= `LIRS_REG_CTRL_RESET;
            r_threshold  <= `LIRS_REG_THRESHOLD_RESET;
            r_frame_h    <= `LIRS_REG_FRAME_H_RESET;
            r_alpha      <= `LIRS_REG_ALPHA_RESET;
            r_iter_limit <= `LIRS_REG_ITER_LIMIT_RESET;
            r_eq_thr     <= `LIRS_REG_EQ_THR_RESET;
            r_cs_thr     <= `LIRS_REG_CS_THR_RESET;
            r_iso_thr    <= `LIRS_REG_ISO_THR_RESET;
            r_min_area   <= `LIRS_REG_MIN_AREA_RESET;
            r_ref_angle  <= `LIRS_REG_REF_ANGLE_RESET;
        end else begin
            if (wr) s_axil_bvalid <= 1'b1;
            else if (s_axil_bready) s_axil_bvalid <= 1'b0;
            if (wr) begin
                case (waddr)
                    `LIRS_REG_CTRL:       r_ctrl       <= merge(r_ctrl,       s_axil_wdata, s_axil_wstrb) & M_CTRL;
                    `LIRS_REG_THRESHOLD:  r_threshold  <= merge(r_threshold,  s_axil_wdata, s_axil_wstrb) & M_THRESHOLD;
                    `LIRS_REG_FRAME_H:    r_frame_h    <= merge(r_frame_h,    s_axil_wdata, s_axil_wstrb) & M_FRAME_H;
                    `LIRS_REG_ALPHA:      r_alpha      <= merge(r_alpha,      s_axil_wdata, s_axil_wstrb) & M_ALPHA;
                    `LIRS_REG_ITER_LIMIT: r_iter_limit <= merge(r_iter_limit, s_axil_wdata, s_axil_wstrb) & M_ITER_LIMIT;
                    `LIRS_REG_EQ_THR:     r_eq_thr     <= merge(r_eq_thr,     s_axil_wdata, s_axil_wstrb) & M_EQ_THR;
                    `LIRS_REG_CS_THR:     r_cs_thr     <= merge(r_cs_thr,     s_axil_wdata, s_axil_wstrb) & M_CS_THR;
                    `LIRS_REG_ISO_THR:    r_iso_thr    <= merge(r_iso_thr,    s_axil_wdata, s_axil_wstrb) & M_ISO_THR;
                    `LIRS_REG_MIN_AREA:   r_min_area   <= merge(r_min_area,   s_axil_wdata, s_axil_wstrb) & M_MIN_AREA;
                    `LIRS_REG_REF_ANGLE:  r_ref_angle  <= merge(r_ref_angle,  s_axil_wdata, s_axil_wstrb) & M_REF_ANGLE;
                    default: ;
                endcase
            end
        end
    end

    assign cfg_ctrl       = r_ctrl[`LIRS_REG_CTRL_WIDTH-1:0];
    assign cfg_threshold  = r_threshold[`LIRS_REG_THRESHOLD_WIDTH-1:0];
    assign cfg_frame_h    = r_frame_h[`LIRS_REG_FRAME_H_WIDTH-1:0];
    assign cfg_alpha      = r_alpha[`LIRS_REG_ALPHA_WIDTH-1:0];
    assign cfg_iter_limit = r_iter_limit[`LIRS_REG_ITER_LIMIT_WIDTH-1:0];
    assign cfg_eq_thr     = r_eq_thr[`LIRS_REG_EQ_THR_WIDTH-1:0];
    assign cfg_cs_thr     = r_cs_thr[`LIRS_REG_CS_THR_WIDTH-1:0];
    assign cfg_iso_thr    = r_iso_thr[`LIRS_REG_ISO_THR_WIDTH-1:0];
    assign cfg_min_area   = r_min_area[`LIRS_REG_MIN_AREA_WIDTH-1:0];
    assign cfg_ref_angle  = r_ref_angle[`LIRS_REG_REF_ANGLE_WIDTH-1:0];

    reg [31:0] rword;
    always @* begin
        case (raddr)
            `LIRS_REG_CTRL:       rword = r_ctrl;
            `LIRS_REG_THRESHOLD:  rword = r_threshold;
            `LIRS_REG_FRAME_H:    rword = r_frame_h;
            `LIRS_REG_ALPHA:      rword = r_alpha;
            `LIRS_REG_ITER_LIMIT: rword = r_iter_limit;
            `LIRS_REG_EQ_THR:     rword = r_eq_thr;
            `LIRS_REG_CS_THR:     rword = r_cs_thr;
            `LIRS_REG_ISO_THR:    rword = r_iso_thr;
            `LIRS_REG_MIN_AREA:   rword = r_min_area;
            `LIRS_REG_REF_ANGLE:  rword = r_ref_angle;
            `LIRS_REG_ID:         rword = `LIRS_REG_ID_RESET;
            `LIRS_REG_CONFIG:     rword = CONFIG;
            `LIRS_REG_FRAMES:     rword = frames;
            `LIRS_REG_DROPPED:    rword = dropped;
            `LIRS_REG_STATUS:     rword = {30'd0, busy, in_frame};
            default:              rword = 32'd0;
        endcase
    end

    assign s_axil_arready = ~s_axil_rvalid;
    assign s_axil_rresp   = 2'b00;
    always @(posedge clk) begin
        if (rst) begin
            s_axil_rvalid <= 1'b0;
        end else if (s_axil_arvalid & s_axil_arready) begin
            s_axil_rvalid <= 1'b1;
            s_axil_rdata  <= rword;
        end else if (s_axil_rready) begin
            s_axil_rvalid <= 1'b0;
        end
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
        // one response per request, none without one
        assert(f_wr_out == {1'b0, s_axil_bvalid});
        assert(f_rd_out == {1'b0, s_axil_rvalid});
        // address and data of a write are taken together
        assert(s_axil_awready == s_axil_wready);
        assert(!(s_axil_awready && !(s_axil_awvalid && s_axil_wvalid)));
        assert(s_axil_bresp == 2'b00 && s_axil_rresp == 2'b00);
    end
    always @(posedge clk) if (f_past && !$past(rst) && !rst) begin
        // a response is held, unchanged, until it is taken
        if ($past(s_axil_bvalid && !s_axil_bready)) assert(s_axil_bvalid);
        if ($past(s_axil_rvalid && !s_axil_rready)) assert(s_axil_rvalid && $stable(s_axil_rdata));
        // a read returns the register as it was when the address was taken
        if ($past(s_axil_arvalid && s_axil_arready)) assert(s_axil_rdata == $past(rword));
        // the configuration changes only by a write
        if (!$past(s_axil_awvalid && s_axil_awready))
            assert($stable({cfg_ctrl, cfg_threshold, cfg_frame_h, cfg_alpha, cfg_iter_limit, cfg_eq_thr,
                            cfg_cs_thr, cfg_iso_thr, cfg_min_area, cfg_ref_angle}));
    end
    // a full-word write to THRESHOLD reads back as its low 8 bits
    always @(posedge clk) if (f_past && !$past(rst) && $past(s_axil_awvalid && s_axil_awready)
                              && $past(waddr) == `LIRS_REG_THRESHOLD && $past(s_axil_wstrb) == 4'hF)
        assert(cfg_threshold == $past(s_axil_wdata[7:0]));
    always @(posedge clk) if (f_past && !rst) begin
        // full rate: one write and one read every other cycle
        cover(s_axil_bvalid && s_axil_bready && $past(s_axil_bvalid && s_axil_bready, 2)
              && s_axil_rvalid && s_axil_rready && $past(s_axil_rvalid && s_axil_rready, 2));
    end
`undef REGS_ASSUME
`endif
endmodule
`default_nettype wire
