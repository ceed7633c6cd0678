// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// UART receiver, 8 data bits, no parity, one stop bit; DIV clocks per bit. A byte whose stop bit is
// low is dropped and reported by a one-cycle `ferr`.
module uart_rx #(
    parameter DIV = 25
) (
    input  wire       clk,
    input  wire       rst,
    input  wire       rxd,
    output reg  [7:0] data,
    output reg        valid,
    output reg        ferr
);
    localparam CW = $clog2(DIV + DIV / 2 + 1);
    localparam [CW-1:0] FIRST = DIV + DIV / 2 - 1;   // start edge to the middle of data bit 0
    localparam [CW-1:0] NEXT  = DIV - 1;

    reg [1:0]    sync;      // the line is asynchronous to clk
    reg          busy;
    reg [3:0]    nbit;      // bits still to sample: 8 data + stop
    reg [CW-1:0] cnt;       // clocks to the next sample point
    reg [7:0]    shift;

    always @(posedge clk) begin
        sync  <= {sync[0], rxd};
        valid <= 1'b0;
        ferr  <= 1'b0;
        if (rst) begin
            sync <= 2'b11;
            busy <= 1'b0;
        end else if (!busy) begin
            if (!sync[1]) begin             // start bit
                busy <= 1'b1;
                nbit <= 4'd9;
                cnt  <= FIRST;
            end
        end else if (cnt != 0) begin
            cnt <= cnt - 1'b1;
        end else begin
            cnt  <= NEXT;
            nbit <= nbit - 1'b1;
            if (nbit != 1) begin
                shift <= {sync[1], shift[7:1]};
            end else begin                  // stop bit
                busy  <= 1'b0;
                data  <= shift;
                valid <= sync[1];
                ferr  <= !sync[1];
            end
        end
    end
endmodule
`default_nettype wire
