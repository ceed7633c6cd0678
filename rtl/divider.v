`default_nettype none
// Restoring division with floor semantics: quo = floor(num / den), rem = num - quo * den in [0, den),
// for a signed num and den >= 1, one quotient bit per cycle (done QUO_W + 2 cycles after start).
// A negative num is divided as u = ~num = -num - 1 >= 0: floor(num / den) = ~(u / den) and
// rem = den - 1 - (u % den). The caller guarantees u < den * 2^QUO_W.
module divider #(
    parameter NUM_W = 55,
    parameter DEN_W = 42,
    parameter QUO_W = 31
) (
    input  wire                    clk,
    input  wire                    rst,
    input  wire                    start,
    input  wire signed [NUM_W-1:0] num,
    input  wire        [DEN_W-1:0] den,
    output reg                     done,
    output wire                    busy,
    output reg  signed [QUO_W:0]   quo,
    output reg         [DEN_W-1:0] rem
);
    generate
        if (QUO_W < 2) begin : bad_QUO_W
            invalid_parameter_QUO_W u();
        end
    endgenerate

    reg  [DEN_W-1:0] d, r;              // divisor, partial remainder (< d)
    reg  [QUO_W-1:0] s;                 // dividend bits still to shift in, then the quotient
    reg              neg, run, fix;
    localparam NB = $clog2(QUO_W);
    localparam [31:0]   LAST32 = QUO_W - 1;
    localparam [NB-1:0] LAST = LAST32[NB-1:0];
    reg  [NB-1:0]    n;                 // quotient bits done

    wire [NUM_W-1:0]       u   = num[NUM_W-1] ? ~num : num;
    wire [NUM_W+DEN_W-1:0] uw  = {{DEN_W{1'b0}}, u};
    wire [NUM_W+DEN_W-1:0] uhi = uw >> QUO_W;
    wire [DEN_W+1:0]       t   = {1'b0, r, s[QUO_W-1]};
    wire [DEN_W+1:0]       dt  = t - {2'b0, d};
    wire                   ge  = ~dt[DEN_W+1];

    always @(posedge clk) begin
        if (rst) begin
            run  <= 1'b0;
            fix  <= 1'b0;
            done <= 1'b0;
        end else begin
            done <= fix;
            fix  <= run && (n == LAST);
            if (start) begin
                d   <= den;
                r   <= uhi[DEN_W-1:0];
                s   <= uw[QUO_W-1:0];
                neg <= num[NUM_W-1];
                n   <= {NB{1'b0}};
                run <= 1'b1;
            end else if (run) begin
                r <= ge ? dt[DEN_W-1:0] : t[DEN_W-1:0];
                s <= {s[QUO_W-2:0], ge};
                n <= n + 1'b1;
                if (n == LAST) run <= 1'b0;
            end
        end
        if (fix) begin
            quo <= neg ? ~{1'b0, s} : {1'b0, s};
            rem <= neg ? d + ~r : r;                   // d - r - 1, one carry chain
        end
    end

    assign busy = run | fix;
    wire unused = &{1'b0, uhi[NUM_W+DEN_W-1:DEN_W], dt[DEN_W], t[DEN_W+1]};
endmodule
`default_nettype wire
