// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// 16x16 unsigned multiply with registered inputs and a registered product: p = a * b two cycles later.
// With LIRS_ECP5 defined it is one ECP5 MULT18X18D using its own input and output registers (Yosys maps
// an inferred multiply to the unregistered block, which stays below 150 MHz); elsewhere it is inferred
// (an iCE40 SB_MAC16).
module mult16 (
    input  wire        clk,
    input  wire [15:0] a,
    input  wire [15:0] b,
    output wire [31:0] p
);
`ifdef LIRS_ECP5
    wire [35:0] q;
    wire [17:0] ae = {2'b00, a};
    wire [17:0] be = {2'b00, b};
    MULT18X18D #(
        .REG_INPUTA_CLK("CLK0"), .REG_INPUTA_CE("CE0"), .REG_INPUTB_CLK("CLK0"), .REG_INPUTB_CE("CE0"),
        .REG_INPUTC_CLK("NONE"), .REG_PIPELINE_CLK("NONE"), .REG_OUTPUT_CLK("CLK0"), .REG_OUTPUT_CE("CE0"),
        .GSR("DISABLED"), .SOURCEB_MODE("B_SHIFT"), .CAS_MATCH_REG("FALSE"),
        .MULT_BYPASS("DISABLED"), .RESETMODE("SYNC")
    ) u_dsp (
        .A0(ae[0]), .A1(ae[1]), .A2(ae[2]), .A3(ae[3]), .A4(ae[4]), .A5(ae[5]),
        .A6(ae[6]), .A7(ae[7]), .A8(ae[8]), .A9(ae[9]), .A10(ae[10]), .A11(ae[11]),
        .A12(ae[12]), .A13(ae[13]), .A14(ae[14]), .A15(ae[15]), .A16(ae[16]), .A17(ae[17]),
        .B0(be[0]), .B1(be[1]), .B2(be[2]), .B3(be[3]), .B4(be[4]), .B5(be[5]),
        .B6(be[6]), .B7(be[7]), .B8(be[8]), .B9(be[9]), .B10(be[10]), .B11(be[11]),
        .B12(be[12]), .B13(be[13]), .B14(be[14]), .B15(be[15]), .B16(be[16]), .B17(be[17]),
        .SIGNEDA(1'b0), .SIGNEDB(1'b0), .SOURCEA(1'b0), .SOURCEB(1'b0),
        .CLK0(clk), .CE0(1'b1), .RST0(1'b0),
        .P0(q[0]), .P1(q[1]), .P2(q[2]), .P3(q[3]), .P4(q[4]), .P5(q[5]),
        .P6(q[6]), .P7(q[7]), .P8(q[8]), .P9(q[9]), .P10(q[10]), .P11(q[11]),
        .P12(q[12]), .P13(q[13]), .P14(q[14]), .P15(q[15]), .P16(q[16]), .P17(q[17]),
        .P18(q[18]), .P19(q[19]), .P20(q[20]), .P21(q[21]), .P22(q[22]), .P23(q[23]),
        .P24(q[24]), .P25(q[25]), .P26(q[26]), .P27(q[27]), .P28(q[28]), .P29(q[29]),
        .P30(q[30]), .P31(q[31]), .P32(q[32]), .P33(q[33]), .P34(q[34]), .P35(q[35])
    );
    assign p = q[31:0];
    wire unused = &{1'b0, q[35:32]};
`else
    reg [15:0] a_r, b_r;
    reg [31:0] p_r;
    always @(posedge clk) begin
        a_r <= a;
        b_r <= b;
        p_r <= a_r * b_r;
    end
    assign p = p_r;
`endif
endmodule
`default_nettype wire
