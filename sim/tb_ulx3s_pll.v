// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// Simulation stand-in for rtl/boards/ulx3s/ulx3s_pll.v (the EHXPLLL primitive has no model): the
// oscillator clock passes through and the lock comes after 16 clocks.
module ulx3s_pll #(
    parameter CLK_MULT = 3
) (
    input  wire clkin,
    output wire clkout,
    output reg  locked
);
    reg [4:0] n;
    initial begin
        n = 5'd0;
        locked = 1'b0;
    end
    assign clkout = clkin;
    always @(posedge clkin) begin
        if (!n[4]) n <= n + 1'b1;
        locked <= n[4];
    end
    wire unused = CLK_MULT[0];
endmodule
`default_nettype wire
