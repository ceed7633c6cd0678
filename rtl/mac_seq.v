`default_nettype none
// A microprogram of multiply-accumulate ops on one wide_mac (one per post_engine thread).
//
// go (a pulse) starts the program pc_first .. pc_last. The caller decodes the op at pc (operands,
// limbs, flags, tag); the decoded op is registered here and issued when the MAC takes it. pc steps
// the cycle after an issue (adv), so that the MAC's ready does not reach the caller's decoder, and
// fresh holds the next op back until its registers have caught up (an op of 4 cycles or more hides
// that). done: every issued result is written; free: nothing is issued or in flight (both
// registered, and low from go on).
module mac_seq #(
    parameter PCW  = 5,
    parameter LA   = 6,
    parameter LB   = 3,
    parameter LACC = 7,
    parameter TAGW = 4
) (
    input  wire                     clk,
    input  wire                     rst,
    input  wire                     go,
    input  wire [PCW-1:0]           pc_first,
    input  wire [PCW-1:0]           pc_last,
    output reg  [PCW-1:0]           pc,
    input  wire signed [17*LA:0]    op_a,
    input  wire signed [17*LB:0]    op_b,
    input  wire [2:0]               op_la,
    input  wire [2:0]               op_lb,
    input  wire [2:0]               op_lacc,
    input  wire                     op_neg,
    input  wire                     op_first,
    input  wire                     op_last,
    input  wire [TAGW-1:0]          op_tag,
    output wire                     res_valid,
    output wire [17*LACC-1:0]       res,
    output wire [TAGW-1:0]          res_tag,
    output wire                     done,
    output wire                     free
);
    reg  [PCW-1:0]          pc_end;
    reg                     run, adv, fresh, done_r, free_r;
    reg  signed [17*LA:0]   a_q;
    reg  signed [17*LB:0]   b_q;
    reg         [2:0]       la_q, lb_q, lacc_q;
    reg                     neg_q, first_q, last_q;
    reg         [TAGW-1:0]  tag_q;
    wire                    ready, idle;
    always @(posedge clk) begin
        {a_q, b_q, la_q, lb_q, lacc_q}  <= {op_a, op_b, op_la, op_lb, op_lacc};
        {neg_q, first_q, last_q, tag_q} <= {op_neg, op_first, op_last, op_tag};
    end
    wide_mac #(.LA(LA), .LB(LB), .LACC(LACC), .TAGW(TAGW)) u_mac (
        .clk(clk), .rst(rst), .op_valid(run && fresh), .op_ready(ready), .op_a(a_q), .op_b(b_q),
        .op_la(la_q), .op_lb(lb_q), .op_lacc(lacc_q), .op_neg(neg_q), .op_first(first_q), .op_last(last_q),
        .op_tag(tag_q), .res_valid(res_valid), .res(res), .res_tag(res_tag), .idle(idle));

    always @(posedge clk) begin
        fresh  <= !adv;
        adv    <= 1'b0;
        done_r <= !run && idle && !res_valid;
        free_r <= !run && idle;
        if (adv) pc <= pc + 1'b1;
        if (run && fresh && ready) begin
            if (pc == pc_end) run <= 1'b0;
            else adv <= 1'b1;
            fresh <= 1'b0;
        end
        if (go) begin
            pc     <= pc_first;
            pc_end <= pc_last;
            run    <= 1'b1;
            adv    <= 1'b0;
            fresh  <= 1'b0;
            done_r <= 1'b0;
            free_r <= 1'b0;
        end
        if (rst) begin
            run <= 1'b0;
            adv <= 1'b0;
        end
    end
    assign done = done_r && !go;
    assign free = free_r && !go;
endmodule
`default_nettype wire
