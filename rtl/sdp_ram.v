`default_nettype none
// Simple dual-port RAM: one write port, one registered read port (ECP5 DP16KD when inferred).
// A read of the address being written returns the old contents.
module sdp_ram #(
    parameter DEPTH = 1024,
    parameter DW    = 18
) (
    input  wire                     clk,
    input  wire                     we,
    input  wire [$clog2(DEPTH)-1:0] waddr,
    input  wire [DW-1:0]            wdata,
    input  wire [$clog2(DEPTH)-1:0] raddr,
    output reg  [DW-1:0]            rdata
);
    reg [DW-1:0] mem [0:DEPTH-1];
    always @(posedge clk) begin
        if (we) mem[waddr] <= wdata;
        rdata <= mem[raddr];
    end
endmodule
`default_nettype wire
