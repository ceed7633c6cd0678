`default_nettype none
// Iterative CORDIC (SPEC 5): CORDIC_ITERS = 24 micro-rotations, done 48 cycles after start.
//   mode 0, vectoring: (x_in, y_in) -> z_out = angle (Z_W = 28-bit binary angle), mag = gain * |(x, y)|;
//                      (0, 0) gives (0, 0).
//   mode 1, rotation:  line angle z_in -> (c_out, s_out) = K 2^18 (cos, sin), rounded to LINE_W = 20 bits,
//                      after folding z_in into [-90, 90) degrees.
// done pulses once the outputs are valid; they hold until the next start.
module cordic (
    input  wire               clk,
    input  wire               rst,
    input  wire               start,
    input  wire               mode,
    input  wire signed [31:0] x_in,
    input  wire signed [31:0] y_in,
    input  wire        [27:0] z_in,
    output reg                done,
    output wire               busy,
    output wire        [27:0] z_out,
    output wire signed [31:0] mag,
    output wire signed [19:0] c_out,
    output wire signed [19:0] s_out
);
    // round(atan(2^-i) / 2pi * 2^28)
    function [27:0] atan_z(input [4:0] i);
        case (i)
            5'd0:  atan_z = 28'd33554432;
            5'd1:  atan_z = 28'd19808338;
            5'd2:  atan_z = 28'd10466182;
            5'd3:  atan_z = 28'd5312797;
            5'd4:  atan_z = 28'd2666708;
            5'd5:  atan_z = 28'd1334654;
            5'd6:  atan_z = 28'd667490;
            5'd7:  atan_z = 28'd333765;
            5'd8:  atan_z = 28'd166885;
            5'd9:  atan_z = 28'd83443;
            5'd10: atan_z = 28'd41722;
            5'd11: atan_z = 28'd20861;
            5'd12: atan_z = 28'd10430;
            5'd13: atan_z = 28'd5215;
            5'd14: atan_z = 28'd2608;
            5'd15: atan_z = 28'd1304;
            5'd16: atan_z = 28'd652;
            5'd17: atan_z = 28'd326;
            5'd18: atan_z = 28'd163;
            5'd19: atan_z = 28'd81;
            5'd20: atan_z = 28'd41;
            5'd21: atan_z = 28'd20;
            5'd22: atan_z = 28'd10;
            default: atan_z = 28'd5;
        endcase
    endfunction

    // Each micro-rotation takes two cycles (shift, then add): the barrel shifter and the adder do not
    // fit one 150 MHz cycle together. The shift cycle also complements the operands that are
    // subtracted, so the add cycle is one carry chain per register (a - b = a + ~b + 1, the + 1 entering
    // through an extra low bit) with no add/subtract multiplexer behind it. The angle table is read
    // straight into at (a registered ROM read on i) and complemented in the add cycle.
    reg               run, rot, ph;
    reg        [4:0]  i;
    reg signed [31:0] x, y, xs, ys;       // xs, ys: the shifted x, y, complemented when subtracted
    reg        [27:0] z, at;              // z mod 2^28; in rotation its sign bit is the sign of the residual
    reg               ccw;                // this step rotates counterclockwise
    wire              zero_in = (x_in == 32'sd0) && (y_in == 32'sd0);
    // the step's direction, taken in the shift cycle from the registers, so that no carry chain
    // feeds a decision in the add cycle
    wire              ccw_n   = rot ? ~z[27] : y[31];
    wire signed [31:0] x_sh   = x >>> i;                      // arithmetic: kept apart from the XOR,
    wire signed [31:0] y_sh   = y >>> i;                      // whose unsigned operand would make it logical
    wire       [32:0] x_sum   = {x, 1'b1} + {ys, ccw};        // ccw ? x - (y >> i) : x + (y >> i)
    wire       [32:0] y_sum   = {y, 1'b1} + {xs, ~ccw};       // ccw ? y + (x >> i) : y - (x >> i)
    wire       [28:0] z_sum   = {z, 1'b1} + {at ^ {28{ccw}}, ccw};   // ccw ? z - atan : z + atan

    always @(posedge clk) begin
        if (rst) begin
            run  <= 1'b0;
            done <= 1'b0;
        end else begin
            done <= run && ph && (i == 5'd23);
            if (start) begin
                rot <= mode;
                i   <= 5'd0;
                ph  <= 1'b0;
                if (mode) begin
                    x   <= 32'sd1 <<< 28;
                    y   <= 32'sd0;
                    z   <= {z_in[26], z_in[26:0]};     // z mod 180 deg, as a signed angle in [-90, 90)
                    run <= 1'b1;
                end else if (zero_in) begin
                    x    <= 32'sd0;
                    y    <= 32'sd0;
                    z    <= 28'd0;
                    done <= 1'b1;
                end else begin
                    x   <= x_in[31] ? -x_in : x_in;    // pre-rotation by 180 degrees into x >= 0
                    y   <= x_in[31] ? -y_in : y_in;
                    z   <= x_in[31] ? 28'h8000000 : 28'd0;
                    run <= 1'b1;
                end
            end else if (run) begin
                ph <= !ph;
                if (!ph) begin
                    xs  <= x_sh ^ {32{~ccw_n}};
                    ys  <= y_sh ^ {32{ccw_n}};
                    ccw <= ccw_n;
                    at  <= atan_z(i);
                end else begin
                    x   <= x_sum[32:1];
                    y   <= y_sum[32:1];
                    z   <= z_sum[28:1];
                    i <= i + 5'd1;
                    if (i == 5'd23) run <= 1'b0;
                end
            end
        end
    end

    wire signed [31:0] c_r = x + 32'sd512;
    wire signed [31:0] s_r = y + 32'sd512;
    wire unused = &{1'b0, x_sum[0], y_sum[0], z_sum[0], z_in[27], c_r[31:30], c_r[9:0], s_r[31:30], s_r[9:0]};   // z_in is mod 180 deg
    assign busy  = run;
    assign z_out = z;
    assign mag   = x;
    assign c_out = c_r[29:10];
    assign s_out = s_r[29:10];
endmodule
`default_nettype wire
