// SPDX-License-Identifier: Apache-2.0
// Generated from reference/lirs/fixed/params.py by lirs.fixed.gen_layout; do not edit.
`default_nettype none
// The parameter ranges of SPEC section 1, checked at elaboration: every module with these parameters
// instantiates it. Tools with elaboration tasks stop on $error; older ones (Icarus 11) on the
// missing module lirs_invalid_parameter.
module lirs_check_params #(
    parameter MAX_W = 4096,
    parameter MAX_H = 4096,
    parameter MAX_RUNS = 65535,
    parameter N_LINES = 8,
    parameter MAX_PARTS = 255
) ();
    generate
        if (MAX_W < 16 || MAX_W > 4096) begin : g_bad_max_w
`ifndef __ICARUS__
            $error("%m: MAX_W = %0d lies outside 16..4096", MAX_W);
`endif
            lirs_invalid_parameter u_stop ();
        end
        if (MAX_H < 16 || MAX_H > 4096) begin : g_bad_max_h
`ifndef __ICARUS__
            $error("%m: MAX_H = %0d lies outside 16..4096", MAX_H);
`endif
            lirs_invalid_parameter u_stop ();
        end
        if (MAX_RUNS < 2 || MAX_RUNS > 65535) begin : g_bad_max_runs
`ifndef __ICARUS__
            $error("%m: MAX_RUNS = %0d lies outside 2..65535", MAX_RUNS);
`endif
            lirs_invalid_parameter u_stop ();
        end
        if (N_LINES < 1 || N_LINES > 8) begin : g_bad_n_lines
`ifndef __ICARUS__
            $error("%m: N_LINES = %0d lies outside 1..8", N_LINES);
`endif
            lirs_invalid_parameter u_stop ();
        end
        if (MAX_PARTS < 1 || MAX_PARTS > 255) begin : g_bad_max_parts
`ifndef __ICARUS__
            $error("%m: MAX_PARTS = %0d lies outside 1..255", MAX_PARTS);
`endif
            lirs_invalid_parameter u_stop ();
        end
    endgenerate
endmodule
`default_nettype wire
