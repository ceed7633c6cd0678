// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// Simple dual-port RAM: one write port, one read port with two registers (address, then data), so read
// data follows its address by two cycles. The data register is the block RAM's own output register:
// an ECP5 DP16KD without it has ~5.8 ns clock-to-out, ~1 ns with it. Yosys does not infer that
// register, so an ECP5 build (LIRS_ECP5) instantiates the DP16KD tiles (up to 16384 words). Other
// targets and simulation infer the RAM, with the address register in fabric and the data register as
// the RAM's synchronous read (an iCE40 SB_RAM40_4K has no other): log2(DEPTH) flip-flops, not DW.
// A word read as it is written is undefined on the tiles, and on inferred RAMs too (no_rw_check: Yosys
// adds no bypass); simulation returns it inverted, so a design that used one fails its tests. INIT is
// the initial content, word 0 in the least significant bits (the post-frame engine's program and
// constants). SINGLE marks a RAM whose reads and writes never share a cycle (a line-table bank is
// written while it streams and read while the post-frame stage holds it), with no initial content:
// an iCE40 UP5K build (LIRS_SPRAM) maps it to SB_SPRAM256KA (16384 x 16 each).
module sdp_ram #(
    parameter DEPTH = 1024,
    parameter DW    = 18,
    parameter [DEPTH*DW-1:0] INIT = 0,
    parameter SINGLE = 0   // no read is wanted in a cycle that writes: one address serves both
) (
    input  wire                     clk,
    input  wire                     we,
    input  wire [$clog2(DEPTH)-1:0] waddr,
    input  wire [DW-1:0]            wdata,
    input  wire [$clog2(DEPTH)-1:0] raddr,
    output wire [DW-1:0]            rdata
);
`ifdef LIRS_ECP5
    localparam TILES = (DEPTH <= 16384);
`else
    localparam TILES = 0;
`endif
    generate
        if (TILES) begin : ebr
`ifdef LIRS_ECP5
            // DP16KD in its widest mode holding DEPTH words: 16384 x 1 .. 1024 x 18; port A writes,
            // port B reads. The word address sits in AD[13:14-AB]; in the x18 mode AD[1:0] are byte
            // enables of the writing port.
            localparam WM = (DEPTH <= 1024) ? 18 : (DEPTH <= 2048) ? 9 : (DEPTH <= 4096) ? 4 :
                            (DEPTH <= 8192) ? 2 : 1;
            localparam AB = (WM == 18) ? 10 : (WM == 9) ? 11 : (WM == 4) ? 12 : (WM == 2) ? 13 : 14;
            localparam NT = (DW + WM - 1) / WM;
            // INITVAL_<row> of tile t: words 16 row .. 16 row + 15 in 20-bit slots (content only in the
            // 1024 x 18 mode, which is what initialised memories use)
            function [319:0] initval(input integer t, input integer row);
                integer w, k;
                begin
                    initval = 320'd0;
                    for (w = 0; w < 16; w = w + 1)
                        for (k = 0; k < 18; k = k + 1)
                            if (WM == 18 && row * 16 + w < DEPTH && t * 18 + k < DW)
                                initval[w * 20 + k] = INIT[(row * 16 + w) * DW + t * 18 + k];
                end
            endfunction
            wire [NT*WM-1:0] wd = {{WM{1'b0}}, wdata};                     // zero-padded to NT tiles
            wire [13:0] wa = ({14'd0, waddr} << (14 - AB)) | ((WM == 18) ? 14'd3 : 14'd0);
            wire [13:0] ra = {14'd0, raddr} << (14 - AB);
            wire [NT*18-1:0] q;
            genvar t;
            for (t = 0; t < NT; t = t + 1) begin : tile
                wire [17:0] di = {18'd0, wd[t*WM +: WM]};
                DP16KD #(.DATA_WIDTH_A(WM), .DATA_WIDTH_B(WM), .REGMODE_A("NOREG"), .REGMODE_B("OUTREG"),
                         .WRITEMODE_A("NORMAL"), .WRITEMODE_B("NORMAL"),
                         .INITVAL_00(initval(t, 0)), .INITVAL_01(initval(t, 1)), .INITVAL_02(initval(t, 2)),
                         .INITVAL_03(initval(t, 3)), .INITVAL_04(initval(t, 4)), .INITVAL_05(initval(t, 5)),
                         .INITVAL_06(initval(t, 6)), .INITVAL_07(initval(t, 7)), .INITVAL_08(initval(t, 8)),
                         .INITVAL_09(initval(t, 9)), .INITVAL_0A(initval(t, 10)), .INITVAL_0B(initval(t, 11)),
                         .INITVAL_0C(initval(t, 12)), .INITVAL_0D(initval(t, 13)), .INITVAL_0E(initval(t, 14)),
                         .INITVAL_0F(initval(t, 15)), .INITVAL_10(initval(t, 16)), .INITVAL_11(initval(t, 17)),
                         .INITVAL_12(initval(t, 18)), .INITVAL_13(initval(t, 19)), .INITVAL_14(initval(t, 20)),
                         .INITVAL_15(initval(t, 21)), .INITVAL_16(initval(t, 22)), .INITVAL_17(initval(t, 23)),
                         .INITVAL_18(initval(t, 24)), .INITVAL_19(initval(t, 25)), .INITVAL_1A(initval(t, 26)),
                         .INITVAL_1B(initval(t, 27)), .INITVAL_1C(initval(t, 28)), .INITVAL_1D(initval(t, 29)),
                         .INITVAL_1E(initval(t, 30)), .INITVAL_1F(initval(t, 31)), .INITVAL_20(initval(t, 32)),
                         .INITVAL_21(initval(t, 33)), .INITVAL_22(initval(t, 34)), .INITVAL_23(initval(t, 35)),
                         .INITVAL_24(initval(t, 36)), .INITVAL_25(initval(t, 37)), .INITVAL_26(initval(t, 38)),
                         .INITVAL_27(initval(t, 39)), .INITVAL_28(initval(t, 40)), .INITVAL_29(initval(t, 41)),
                         .INITVAL_2A(initval(t, 42)), .INITVAL_2B(initval(t, 43)), .INITVAL_2C(initval(t, 44)),
                         .INITVAL_2D(initval(t, 45)), .INITVAL_2E(initval(t, 46)), .INITVAL_2F(initval(t, 47)),
                         .INITVAL_30(initval(t, 48)), .INITVAL_31(initval(t, 49)), .INITVAL_32(initval(t, 50)),
                         .INITVAL_33(initval(t, 51)), .INITVAL_34(initval(t, 52)), .INITVAL_35(initval(t, 53)),
                         .INITVAL_36(initval(t, 54)), .INITVAL_37(initval(t, 55)), .INITVAL_38(initval(t, 56)),
                         .INITVAL_39(initval(t, 57)), .INITVAL_3A(initval(t, 58)), .INITVAL_3B(initval(t, 59)),
                         .INITVAL_3C(initval(t, 60)), .INITVAL_3D(initval(t, 61)), .INITVAL_3E(initval(t, 62)),
                         .INITVAL_3F(initval(t, 63))) ram (
                    .CLKA(clk), .CEA(1'b1), .OCEA(1'b1), .WEA(we), .RSTA(1'b0),
                    .CSA0(1'b0), .CSA1(1'b0), .CSA2(1'b0),
                    .ADA0(wa[0]), .ADA1(wa[1]), .ADA2(wa[2]), .ADA3(wa[3]), .ADA4(wa[4]), .ADA5(wa[5]),
                    .ADA6(wa[6]), .ADA7(wa[7]), .ADA8(wa[8]), .ADA9(wa[9]), .ADA10(wa[10]), .ADA11(wa[11]),
                    .ADA12(wa[12]), .ADA13(wa[13]),
                    .DIA0(di[0]), .DIA1(di[1]), .DIA2(di[2]), .DIA3(di[3]), .DIA4(di[4]), .DIA5(di[5]),
                    .DIA6(di[6]), .DIA7(di[7]), .DIA8(di[8]), .DIA9(di[9]), .DIA10(di[10]), .DIA11(di[11]),
                    .DIA12(di[12]), .DIA13(di[13]), .DIA14(di[14]), .DIA15(di[15]), .DIA16(di[16]),
                    .DIA17(di[17]),
                    .CLKB(clk), .CEB(1'b1), .OCEB(1'b1), .WEB(1'b0), .RSTB(1'b0),
                    .CSB0(1'b0), .CSB1(1'b0), .CSB2(1'b0),
                    .ADB0(ra[0]), .ADB1(ra[1]), .ADB2(ra[2]), .ADB3(ra[3]), .ADB4(ra[4]), .ADB5(ra[5]),
                    .ADB6(ra[6]), .ADB7(ra[7]), .ADB8(ra[8]), .ADB9(ra[9]), .ADB10(ra[10]), .ADB11(ra[11]),
                    .ADB12(ra[12]), .ADB13(ra[13]),
                    .DIB0(1'b0), .DIB1(1'b0), .DIB2(1'b0), .DIB3(1'b0), .DIB4(1'b0), .DIB5(1'b0),
                    .DIB6(1'b0), .DIB7(1'b0), .DIB8(1'b0), .DIB9(1'b0), .DIB10(1'b0), .DIB11(1'b0),
                    .DIB12(1'b0), .DIB13(1'b0), .DIB14(1'b0), .DIB15(1'b0), .DIB16(1'b0), .DIB17(1'b0),
                    .DOB0(q[18*t]), .DOB1(q[18*t+1]), .DOB2(q[18*t+2]), .DOB3(q[18*t+3]),
                    .DOB4(q[18*t+4]), .DOB5(q[18*t+5]), .DOB6(q[18*t+6]), .DOB7(q[18*t+7]),
                    .DOB8(q[18*t+8]), .DOB9(q[18*t+9]), .DOB10(q[18*t+10]), .DOB11(q[18*t+11]),
                    .DOB12(q[18*t+12]), .DOB13(q[18*t+13]), .DOB14(q[18*t+14]), .DOB15(q[18*t+15]),
                    .DOB16(q[18*t+16]), .DOB17(q[18*t+17]));
                localparam N = ((t + 1) * WM > DW) ? DW - t * WM : WM;   // data bits in this tile
                assign rdata[t*WM +: N] = q[18*t +: N];
            end
`endif
        end else if (SINGLE != 0) begin : sp
            // one address for both ports: a write takes it, and q holds (simulation inverts it, so a
            // design that used the read a write displaced fails its tests)
`ifdef LIRS_SPRAM
            (* ram_style = "huge" *)
`endif
            reg [DW-1:0]            mem [0:DEPTH-1];
            reg [$clog2(DEPTH)-1:0] ra;
            reg [DW-1:0]            q;
            wire [$clog2(DEPTH)-1:0] a = we ? waddr : ra;
            always @(posedge clk) begin
                ra <= raddr;
                if (we) mem[a] <= wdata;
`ifdef SYNTHESIS
                if (!we) q <= mem[a];
`else
                q <= we ? ~q : mem[a];
`endif
            end
            assign rdata = q;
        end else begin : inf
            (* no_rw_check *)
            reg [DW-1:0]            mem [0:DEPTH-1];
            reg [$clog2(DEPTH)-1:0] ra;
            reg [DW-1:0]            q;
            integer k;
            initial
                for (k = 0; k < DEPTH; k = k + 1)
                    mem[k] = INIT[k*DW +: DW];
            wire clash;                      // the word is written as it is read (at the tiles' or here)
`ifdef SYNTHESIS
            assign clash = 1'b0;
`else
            reg  clash_tile;
            always @(posedge clk) clash_tile <= we && waddr == raddr;
            assign clash = clash_tile || (we && waddr == ra);
`endif
            always @(posedge clk) begin
                if (we) mem[waddr] <= wdata;
                ra <= raddr;
                q  <= mem[ra] ^ {DW{clash}};
            end
            assign rdata = q;
        end
    endgenerate
endmodule
`default_nettype wire
