// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// A free post_seq for rtl/formal/post_frame.sby: the program's writes, reads and walks' timing are any
// values, and only its event order is kept (post_frame.lst main, per frame: take_frame,
// free_descriptor, label_parts, then per record take_part, any walks and take_runs and send_record, then
// release_table; each event holds until ev_ready). This
// module replaces rtl/post/post_seq.v in that check, so the check covers every program with that order.
module post_seq #(
    parameter AW         = 10,
    parameter PROG_DEPTH = 512,
    parameter REGS_DEPTH = 1024,
    parameter PW         = 17 + 3 * AW,
    parameter [PROG_DEPTH*PW-1:0] PROG = 0,
    parameter [REGS_DEPTH*16-1:0] REGS = 0
) (
    input  wire        clk,
    input  wire        rst,
    output wire [AW-1:0]  in_addr,
    input  wire [15:0] in_data,
    output reg         out_we,
    output reg  [AW-1:0]  out_addr,
    output reg  [15:0] out_data,
    output wire        ev_valid,
    output wire [3:0]  ev_code,
    input  wire        ev_ready,
    input  wire        ext_en,
    input  wire [AW-1:0]  ext_ra, ext_rb,
    output wire [15:0] ext_da, ext_db,
    input  wire        ext_we,
    input  wire [AW-1:0]  ext_wa,
    input  wire [15:0] ext_wd
);
    localparam [3:0] E_TAKE = 4'd0, E_FREE = 4'd1, E_LABEL = 4'd2, E_PART = 4'd3, E_WALK_OV = 4'd4,
                     E_WALK = 4'd5, E_RELEASE = 4'd6, E_SEND = 4'd7, E_RUN = 4'd8;
    (* anyseq *) reg [AW-1:0]  f_in_addr;
    (* anyseq *) reg        f_we;
    (* anyseq *) reg [AW-1:0]  f_addr;
    (* anyseq *) reg [15:0] f_data, f_da, f_db;
    (* anyseq *) reg        f_valid;
    (* anyseq *) reg [3:0]  f_code;
    assign in_addr  = f_in_addr;
    assign ev_valid = f_valid;
    assign ev_code  = f_code;
    assign ext_da   = f_da;
    assign ext_db   = f_db;
    always @(posedge clk) {out_we, out_addr, out_data} <= {f_we, f_addr, f_data};

    reg f_past = 1'b0;
    always @(posedge clk) f_past <= 1'b1;
    // 0 take, 1 free, 2 label, 3 take_part, 4 walks or send, 5 take_part or release
    reg [2:0] f_phase;
    wire      done = ev_valid && ev_ready;
    always @(posedge clk)
        if (rst) f_phase <= 3'd0;
        else if (done)
            case (ev_code)
                E_TAKE:    f_phase <= 3'd1;
                E_FREE:    f_phase <= 3'd2;
                E_LABEL:   f_phase <= 3'd3;
                E_PART:    f_phase <= 3'd4;
                E_SEND:    f_phase <= 3'd5;
                E_RELEASE: f_phase <= 3'd0;
                default:   f_phase <= f_phase;
            endcase
    always @(*) if (ev_valid)
        case (f_phase)
            3'd0: assume(ev_code == E_TAKE);
            3'd1: assume(ev_code == E_FREE);
            3'd2: assume(ev_code == E_LABEL);
            3'd3: assume(ev_code == E_PART);
            3'd4: assume(ev_code == E_WALK_OV || ev_code == E_WALK || ev_code == E_RUN || ev_code == E_SEND);
            default: assume(ev_code == E_PART || ev_code == E_RELEASE);
        endcase
    always @(posedge clk) if (f_past && !$past(rst) && !rst && $past(ev_valid && !ev_ready))
        assume(ev_valid && $stable(ev_code));
    wire unused = &{1'b0, in_data, ext_en, ext_ra, ext_rb, ext_we, ext_wa, ext_wd};
endmodule
`default_nettype wire
