// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// ULX3S (LFE5U-25F) board top: lirs_core behind the FTDI UART (protocol in uart_link.v). The core runs
// at 25 MHz x CLK_MULT from the PLL; FIRE1 (btn[1]) resets. LEDs: 0 heartbeat, 1 running (PLL locked,
// out of reset), 2 receiving a frame, 3 sending a record, 4 link error (sticky), 7..5 records sent mod 8.
// A command left incomplete for TIMEOUT_MS is abandoned (uart_link.v).
module ulx3s_top #(
    parameter CLK_MULT   = 3,
    parameter BAUD       = 3000000,
    parameter TIMEOUT_MS = 100
) (
    input  wire       clk_25mhz,
    input  wire [6:0] btn,
    output wire [7:0] led,
    input  wire       ftdi_txd,        // FTDI transmits, the FPGA receives
    output wire       ftdi_rxd,
    output wire       wifi_gpio0       // held high: a low level lets the ESP32 reset the board
);
    localparam CLK_HZ = 25000000 * CLK_MULT;
    localparam DIV    = (CLK_HZ + BAUD / 2) / BAUD;

    wire clk, locked;
    ulx3s_pll #(.CLK_MULT(CLK_MULT)) u_pll (.clkin(clk_25mhz), .clkout(clk), .locked(locked));

    // reset while the PLL is unlocked or FIRE1 is held, and 1024 clocks after
    reg [1:0] lock_s, btn_s;
    reg [9:0] hold;
    reg       rst;
    always @(posedge clk) begin
        lock_s <= {lock_s[0], locked};
        btn_s  <= {btn_s[0], btn[1]};
        if (!lock_s[1] || btn_s[1]) begin
            hold <= 10'd0;
            rst  <= 1'b1;
        end else if (&hold) begin
            rst <= 1'b0;
        end else begin
            hold <= hold + 1'b1;
        end
    end

    wire [7:0]  v_tdata, awaddr, araddr;
    wire        v_tvalid, v_tready, v_tuser, v_tlast;
    wire        awvalid, awready, wvalid, wready, bvalid, bready, arvalid, arready, rvalid, rready;
    wire [31:0] wdata, rdata, r_tdata;
    wire [3:0]  wstrb;
    wire [1:0]  bresp, rresp;
    wire        r_tvalid, r_tready, r_tlast, receiving, sending, core_rst, error;

    uart_link #(.DIV(DIV), .TIMEOUT(CLK_HZ / 1000 * TIMEOUT_MS)) u_link (
        .clk(clk), .rst(rst), .rxd(ftdi_txd), .txd(ftdi_rxd),
        .v_tdata(v_tdata), .v_tvalid(v_tvalid), .v_tready(v_tready), .v_tuser(v_tuser), .v_tlast(v_tlast),
        .awaddr(awaddr), .awvalid(awvalid), .awready(awready), .wdata(wdata), .wstrb(wstrb), .wvalid(wvalid),
        .wready(wready), .bresp(bresp), .bvalid(bvalid), .bready(bready), .araddr(araddr), .arvalid(arvalid),
        .arready(arready), .rdata(rdata), .rresp(rresp), .rvalid(rvalid), .rready(rready),
        .r_tdata(r_tdata), .r_tvalid(r_tvalid), .r_tready(r_tready), .r_tlast(r_tlast),
        .receiving(receiving), .sending(sending), .core_rst(core_rst), .error(error));

    lirs_core core (
        .clk(clk), .rst(rst || core_rst),
        .s_axis_video_tdata(v_tdata), .s_axis_video_tvalid(v_tvalid), .s_axis_video_tready(v_tready),
        .s_axis_video_tuser(v_tuser), .s_axis_video_tlast(v_tlast),
        .s_axil_awaddr(awaddr), .s_axil_awvalid(awvalid), .s_axil_awready(awready), .s_axil_wdata(wdata),
        .s_axil_wstrb(wstrb), .s_axil_wvalid(wvalid), .s_axil_wready(wready), .s_axil_bresp(bresp),
        .s_axil_bvalid(bvalid), .s_axil_bready(bready), .s_axil_araddr(araddr), .s_axil_arvalid(arvalid),
        .s_axil_arready(arready), .s_axil_rdata(rdata), .s_axil_rresp(rresp), .s_axil_rvalid(rvalid),
        .s_axil_rready(rready),
        .m_axis_rec_tdata(r_tdata), .m_axis_rec_tvalid(r_tvalid), .m_axis_rec_tready(r_tready),
        .m_axis_rec_tlast(r_tlast));

    reg [25:0] beat;
    reg [2:0]  records;
    always @(posedge clk) begin
        beat <= beat + 1'b1;
        if (rst) records <= 3'd0;
        else if (r_tvalid && r_tready && r_tlast) records <= records + 1'b1;
    end

    assign led        = {records, error, sending, receiving, !rst, beat[25]};
    assign wifi_gpio0 = 1'b1;
    wire unused = ^{btn[6:2], btn[0]};
endmodule
`default_nettype wire
