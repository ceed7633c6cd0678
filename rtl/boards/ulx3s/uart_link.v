// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// Byte protocol between a UART and lirs_core (8N1, DIV clocks per bit; reference/lirs/board.py is the
// host side). Host to board, multi-byte values little-endian:
//   'W' ADDR D0 D1 D2 D3    register write over AXI4-Lite, no reply
//   'R' ADDR                register read; the board answers 'V' D0 D1 D2 D3
//   'F' W0 W1 H0 H1 PIXELS  a frame of W x H pixel bytes, row by row: SOF on the first, EOL on every W-th
//   'X'                     reset the core (registers to their reset values, frame counter to 0)
// Board to host: 'V' + 4 bytes (read reply), 'D' + 36 words of 4 bytes (a record per part). A record
// in progress is finished before a reply is sent. A command left incomplete for TIMEOUT clocks is
// abandoned (the host resynchronises by pausing). The host keeps at most two frames without a record
// and one read without a reply, and resets only when nothing is in flight; then no byte ever waits
// longer than one byte time here. `error` is sticky
// until reset: overrun, a stop bit missing, an unknown command, a reply overwritten, an AXI error response.
module uart_link #(
    parameter DIV     = 25,
    parameter TIMEOUT = 7500000
) (
    input  wire        clk,
    input  wire        rst,
    input  wire        rxd,
    output wire        txd,
    output wire [7:0]  v_tdata,
    output wire        v_tvalid,
    input  wire        v_tready,
    output wire        v_tuser,
    output wire        v_tlast,
    output wire [7:0]  awaddr,
    output reg         awvalid,
    input  wire        awready,
    output wire [31:0] wdata,
    output wire [3:0]  wstrb,
    output reg         wvalid,
    input  wire        wready,
    input  wire [1:0]  bresp,
    input  wire        bvalid,
    output wire        bready,
    output wire [7:0]  araddr,
    output reg         arvalid,
    input  wire        arready,
    input  wire [31:0] rdata,
    input  wire [1:0]  rresp,
    input  wire        rvalid,
    output wire        rready,
    input  wire [31:0] r_tdata,
    input  wire        r_tvalid,
    output wire        r_tready,
    input  wire        r_tlast,
    output wire        receiving,
    output wire        sending,
    output reg         core_rst,
    output reg         error
);
    localparam [2:0] S_IDLE = 3'd0, S_WADDR = 3'd1, S_WDATA = 3'd2, S_WAXI = 3'd3,
                     S_RADDR = 3'd4, S_RAXI = 3'd5, S_HDR = 3'd6, S_PIX = 3'd7;
    localparam [1:0] T_IDLE = 2'd0, T_REPLY = 2'd1, T_REC = 2'd2;

    wire [7:0] rx_data;
    wire       rx_valid, rx_ferr, tx_ready;
    reg  [7:0] tx_data;
    reg  [1:0] tstate;
    reg  [2:0] idx;                 // transmit: 0 the tag byte, 1..4 the bytes of the current word
    wire       tx_valid = tstate == T_REPLY || (tstate == T_REC && r_tvalid);

    uart_rx #(.DIV(DIV)) u_rx (.clk(clk), .rst(rst), .rxd(rxd), .data(rx_data), .valid(rx_valid), .ferr(rx_ferr));
    uart_tx #(.DIV(DIV)) u_tx (.clk(clk), .rst(rst), .data(tx_data), .valid(tx_valid), .ready(tx_ready),
                                .txd(txd));

    // ---- receive: one byte held for the parser, commands, frame beats
    reg  [2:0]    state;
    reg  [7:0]    hb, addr;
    reg           hb_valid;
    reg  [1:0]    nb;               // bytes of a 4-byte field received so far
    reg  [31:0]   val;              // write data, or the frame header {H, W}
    reg  [15:0]   x, y, last_x, last_y;
    reg  [31:0]   reply;
    reg           reply_full;
    reg  [31:0]   idle;             // clocks spent waiting for the host inside a command
    wire [31:0]   val_next = {hb, val[31:8]};
    wire          take = hb_valid && state != S_WAXI && state != S_RAXI && (state != S_PIX || v_tready);
    wire          reply_sent;

    assign v_tdata  = hb;
    assign v_tvalid = state == S_PIX && hb_valid;
    assign v_tuser  = x == 16'd0 && y == 16'd0;
    assign v_tlast  = x == last_x;
    assign awaddr   = addr;
    assign araddr   = addr;
    assign wdata    = val;
    assign wstrb    = 4'hF;
    assign bready   = state == S_WAXI;
    assign rready   = state == S_RAXI;
    assign receiving = state == S_PIX;

    always @(posedge clk) begin
        if (rx_valid) hb <= rx_data;
        if (rx_valid) hb_valid <= 1'b1;
        else if (take) hb_valid <= 1'b0;
        if (state == S_IDLE || state == S_WAXI || state == S_RAXI || hb_valid) idle <= 32'd0;
        else idle <= idle + 1'b1;
        if (reply_sent) reply_full <= 1'b0;
        core_rst <= 1'b0;
        if ((rx_valid && hb_valid && !take) || rx_ferr) error <= 1'b1;
        case (state)
            S_IDLE: if (take) begin
                nb <= 2'd0;
                case (hb)
                    "W": state <= S_WADDR;
                    "R": state <= S_RADDR;
                    "F": state <= S_HDR;
                    "X": core_rst <= 1'b1;
                    default: error <= 1'b1;
                endcase
            end
            S_WADDR: if (take) begin
                addr  <= hb;
                state <= S_WDATA;
            end
            S_WDATA: if (take) begin
                val <= val_next;
                nb  <= nb + 1'b1;
                if (nb == 2'd3) begin
                    awvalid <= 1'b1;
                    wvalid  <= 1'b1;
                    state   <= S_WAXI;
                end
            end
            S_WAXI: begin
                if (awready) awvalid <= 1'b0;
                if (wready) wvalid <= 1'b0;
                if (bvalid) begin
                    if (bresp != 2'b00) error <= 1'b1;
                    state <= S_IDLE;
                end
            end
            S_RADDR: if (take) begin
                addr    <= hb;
                arvalid <= 1'b1;
                state   <= S_RAXI;
            end
            S_RAXI: begin
                if (arready) arvalid <= 1'b0;
                if (rvalid) begin
                    if (rresp != 2'b00 || (reply_full && !reply_sent)) error <= 1'b1;
                    reply      <= rdata;
                    reply_full <= 1'b1;
                    state      <= S_IDLE;
                end
            end
            S_HDR: if (take) begin
                val <= val_next;
                nb  <= nb + 1'b1;
                if (nb == 2'd3) begin
                    last_x <= val_next[15:0] - 1'b1;
                    last_y <= val_next[31:16] - 1'b1;
                    x      <= 16'd0;
                    y      <= 16'd0;
                    state  <= val_next[15:0] == 16'd0 || val_next[31:16] == 16'd0 ? S_IDLE : S_PIX;
                end
            end
            default: if (take) begin    // S_PIX: the core took the beat
                x <= x == last_x ? 16'd0 : x + 1'b1;
                if (x == last_x) begin
                    y <= y + 1'b1;
                    if (y == last_y) state <= S_IDLE;
                end
            end
        endcase
        if (idle == TIMEOUT - 1) state <= S_IDLE;
        if (rst) begin
            state      <= S_IDLE;
            hb_valid   <= 1'b0;
            reply_full <= 1'b0;
            awvalid    <= 1'b0;
            wvalid     <= 1'b0;
            arvalid    <= 1'b0;
            core_rst   <= 1'b0;
            error      <= 1'b0;
        end
    end

    // ---- transmit: read replies and records, one message at a time
    wire [31:0] word = tstate == T_REPLY ? reply : r_tdata;

    assign sending    = tstate == T_REC;
    assign r_tready   = sending && r_tvalid && idx == 3'd4 && tx_ready;
    assign reply_sent = tstate == T_REPLY && idx == 3'd4 && tx_ready;

    always @(*) begin
        case (idx)
            3'd0: tx_data = sending ? "D" : "V";
            3'd1: tx_data = word[7:0];
            3'd2: tx_data = word[15:8];
            3'd3: tx_data = word[23:16];
            default: tx_data = word[31:24];
        endcase
    end

    always @(posedge clk) begin
        if (tstate == T_IDLE) begin
            idx <= 3'd0;
            if (reply_full) tstate <= T_REPLY;
            else if (r_tvalid) tstate <= T_REC;
        end else if (tx_valid && tx_ready) begin
            idx <= idx == 3'd4 ? 3'd1 : idx + 1'b1;
            if (reply_sent || (r_tready && r_tlast)) tstate <= T_IDLE;
        end
        if (rst || core_rst) tstate <= T_IDLE;     // a core reset ends a record in progress
    end
endmodule
`default_nettype wire
