// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// UART transmitter, 8 data bits, no parity, one stop bit; DIV clocks per bit. A byte is taken when
// valid && ready.
module uart_tx #(
    parameter DIV = 25
) (
    input  wire       clk,
    input  wire       rst,
    input  wire [7:0] data,
    input  wire       valid,
    output wire       ready,
    output wire       txd
);
    localparam CW = $clog2(DIV);
    localparam [CW-1:0] NEXT = DIV - 1;

    reg [9:0]    shift;     // {stop, data, start}, sent from bit 0
    reg [3:0]    nbit;      // bits still to send
    reg [CW-1:0] cnt;

    assign ready = nbit == 0;
    assign txd   = shift[0];

    always @(posedge clk) begin
        if (rst) begin
            shift <= 10'h3FF;
            nbit  <= 4'd0;
        end else if (nbit == 0) begin
            if (valid) begin
                shift <= {1'b1, data, 1'b0};
                nbit  <= 4'd10;
                cnt   <= NEXT;
            end
        end else if (cnt != 0) begin
            cnt <= cnt - 1'b1;
        end else begin
            shift <= {1'b1, shift[9:1]};
            nbit  <= nbit - 1'b1;
            cnt   <= NEXT;
        end
    end
endmodule
`default_nettype wire
