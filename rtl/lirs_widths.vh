// SPDX-License-Identifier: Apache-2.0
// Generated from reference/lirs/fixed/params.py by lirs.fixed.gen_layout; do not edit.
// Include inside a module with the parameters MAX_W, MAX_H and MAX_RUNS (their ranges are checked by
// lirs_check_params): the contract constants and every width of SPEC section 2.
/* verilator lint_off UNUSEDPARAM */
function integer lirs_max(input integer a, input integer b);
    lirs_max = (a > b) ? a : b;
endfunction
localparam ANGLE_W = 24;
localparam Z_W = 28;
localparam CORDIC_W = 32;
localparam CORDIC_ITERS = 24;
localparam NORM_BITS = 29;
localparam LINE_W = 20;
localparam CENT_FRAC = 16;
localparam Q_FRAC = 16;
localparam XW = $clog2(MAX_W);
localparam YW = $clog2(MAX_H);
localparam RW = $clog2(MAX_RUNS + 1);
localparam NW = XW + YW + 1;
localparam MW00 = XW + YW + 1;
localparam MW01 = XW + 2 * YW + 1;
localparam MW02 = XW + 3 * YW + 1;
localparam MW03 = XW + 4 * YW + 1;
localparam MW10 = 2 * XW + YW + 1;
localparam MW11 = 2 * XW + 2 * YW + 1;
localparam MW12 = 2 * XW + 3 * YW + 1;
localparam MW20 = 3 * XW + YW + 1;
localparam MW21 = 3 * XW + 2 * YW + 1;
localparam MW30 = 4 * XW + YW + 1;
localparam SW0 = XW + 1;
localparam SW1 = 2 * XW + 1;
localparam SW2 = 3 * XW + 1;
localparam SW3 = 4 * XW + 1;
localparam M2_W = NW + lirs_max(lirs_max(MW20, MW11), MW02) + 2;
localparam M3_W = 2 * NW + lirs_max(lirs_max(lirs_max(MW30, MW21), MW12), MW03) + 5;
localparam D_W = NW + LINE_W - 1;
localparam K_W = LINE_W + lirs_max(NW + YW, MW10) + 1;
localparam Q_W = LINE_W + lirs_max(XW, YW) + 1;
localparam DIR_W = NW + lirs_max(MW10, MW01) + 2;
localparam CENT_W = lirs_max(XW, YW) + CENT_FRAC;
/* verilator lint_on UNUSEDPARAM */
