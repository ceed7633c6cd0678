// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// ECP5 PLL: clkout = 25 MHz x CLK_MULT from the ULX3S 25 MHz oscillator, VCO near 600 MHz (400..800
// allowed). The dividers and analog settings are those yowasp-ecppll gives for the same frequency.
module ulx3s_pll #(
    parameter CLK_MULT = 3
) (
    input  wire clkin,
    output wire clkout,
    output wire locked
);
    localparam MHZ     = 25 * CLK_MULT;
    localparam OUT_DIV = (600 + MHZ / 2) / MHZ;

    generate if (CLK_MULT < 2 || CLK_MULT > 6) begin : bad_CLK_MULT
        invalid_parameter_CLK_MULT u ();
    end endgenerate

    (* ICP_CURRENT = "12" *) (* LPF_RESISTOR = "8" *) (* MFG_ENABLE_FILTEROPAMP = "1" *) (* MFG_GMCREF_SEL = "2" *)
    EHXPLLL #(
        .PLLRST_ENA("DISABLED"), .INTFB_WAKE("DISABLED"), .STDBY_ENABLE("DISABLED"), .DPHASE_SOURCE("DISABLED"),
        .OUTDIVIDER_MUXA("DIVA"), .OUTDIVIDER_MUXB("DIVB"), .OUTDIVIDER_MUXC("DIVC"), .OUTDIVIDER_MUXD("DIVD"),
        .CLKI_DIV(1), .CLKFB_DIV(CLK_MULT), .FEEDBK_PATH("CLKOP"),
        .CLKOP_ENABLE("ENABLED"), .CLKOP_DIV(OUT_DIV), .CLKOP_CPHASE(OUT_DIV / 2), .CLKOP_FPHASE(0)
    ) pll (
        .RST(1'b0), .STDBY(1'b0), .CLKI(clkin), .CLKOP(clkout), .CLKFB(clkout), .CLKINTFB(),
        .PHASESEL0(1'b0), .PHASESEL1(1'b0), .PHASEDIR(1'b1), .PHASESTEP(1'b1), .PHASELOADREG(1'b1),
        .PLLWAKESYNC(1'b0), .ENCLKOP(1'b0), .LOCK(locked)
    );
endmodule
`default_nettype wire
