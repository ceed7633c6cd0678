// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// line_table (SPEC 3.3): run extraction into a double-buffered table, and the bank allocator.
//
// Each bank holds a run table of MAX_RUNS x {y, xb, xa} in raster order, one RAM, single-port (SINGLE:
// written while the bank streams, read while the post-frame stage holds it). A RAM per bank takes the
// two writes of a SOF beat that cuts the previous frame's open line and opens a one-pixel line.
//
// Banks go to frames alternately: free -> streaming (alloc) -> closed, descriptor pending (three
// cycles after the close, once this table's last writes are done and lirs_regs has latched the
// bank's register page) -> held by the post-frame stage (desc accepted) -> free
// (rd_release). Descriptors come in frame order. The read port addresses the bank of the descriptor
// accepted last (also in the accept's cycle); its data follows its address by two cycles (sdp_ram).
module line_table (clk, rst, ev_sof, ev_bank, ev_pix, ev_part, ev_x, ev_y, ev_eol, ev_cut, ev_cut_y, alloc,
                  next_bank, next_free, ev_close, page_busy, desc_valid, desc_ready, desc_bank, desc_n_runs,
                  desc_full, desc_y_f, rd_addr, rd_data, rd_release);
    parameter MAX_W    = 2048;
    parameter MAX_H    = 2048;
    parameter MAX_RUNS = 4096;
`include "lirs_widths.vh"

    input  wire               clk;
    input  wire               rst;
    input  wire               ev_sof;
    input  wire               ev_bank;
    input  wire               ev_pix;
    input  wire               ev_part;
    input  wire [XW-1:0]      ev_x;
    input  wire [YW-1:0]      ev_y;
    input  wire               ev_eol;
    input  wire               ev_cut;
    input  wire [YW-1:0]      ev_cut_y;
    input  wire               alloc;       // a frame takes next_bank
    output reg                next_bank;
    output wire               next_free;
    input  wire [1:0]         ev_close;    // per bank: its frame closed with this event
    input  wire [1:0]         page_busy;   // per bank: its registers are not yet latched (lirs_regs)
    output wire               desc_valid;
    input  wire               desc_ready;
    output reg                desc_bank;
    output wire [RW-1:0]      desc_n_runs;
    output wire               desc_full;   // runs_full: a run did not fit ...
    output wire [YW-1:0]      desc_y_f;    // ... the line of the first one
    input  wire [RW-1:0]      rd_addr;
    output wire [YW+2*XW-1:0] rd_data;
    input  wire               rd_release;  // the post-frame stage is done with its bank
    localparam AW = $clog2(MAX_RUNS);                     // run-table address
    localparam [RW-1:0] LAST = MAX_RUNS[RW-1:0] - 1'b1;  // index of the last run that fits

    // Run extraction over the accepted pixels of the open line: [xa, xb] is the open run.
    reg          in_run;
    reg [XW-1:0] xa, xb;
    wire         was_run  = in_run & ~ev_sof;             // a SOF starts a new line
    wire         run_open = ev_pix ? ev_part : was_run;   // after the beat
    wire [XW-1:0] xa_n    = (ev_part & ~was_run) ? ev_x : xa;
    wire [XW-1:0] xb_n    = ev_part ? ev_x : xb;
    // the beat ends the open run (a background pixel, or the line end); the cut ends the old one
    wire         wr_cur   = (ev_pix & ~ev_part & was_run) | (ev_eol & run_open);
    wire         wr_cut   = ev_cut & in_run;
    always @(posedge clk) begin
        if (rst)
            in_run <= 1'b0;
        else if (ev_pix | ev_eol)
            in_run <= run_open & ~ev_eol;
        xa <= xa_n;
        xb <= xb_n;
    end

    // Bank manager.
    reg [1:0] busy, ready, closing, closed;
    reg       post_bank;                                  // bank of the last accepted descriptor
    wire      accept = desc_valid & desc_ready;
    wire [1:0] released = {rd_release & post_bank, rd_release & ~post_bank};
    wire [1:0] busy_n   = (busy | ({1'b0, alloc} << next_bank)) & ~released;
    wire       nbank_n  = alloc ? ~next_bank : next_bank;
    reg        free_r;                                    // ~busy[next_bank], registered: it gates tready
    // ~busy_n[nbank_n] with alloc last (it comes from the input handshake): the bank after the one
    // alloc takes, or the same one
    wire       free_same  = ~busy[next_bank] | released[next_bank];
    wire       free_other = ~busy[~next_bank] | released[~next_bank];
    assign next_free  = free_r;
    assign desc_valid = ready[desc_bank] & ~page_busy[desc_bank];
    always @(posedge clk) begin
        if (rst) begin
            busy      <= 2'b00;
            free_r    <= 1'b1;
            ready     <= 2'b00;
            closing   <= 2'b00;
            closed    <= 2'b00;
            next_bank <= 1'b0;
            desc_bank <= 1'b0;
            post_bank <= 1'b0;
        end else begin
            busy   <= busy_n;
            free_r <= alloc ? free_other : free_same;
            closing <= ev_close;                          // the frame's last writes: this table's stage 2,
            closed  <= closing;                           // moment_acc's snapshot a cycle later
            ready  <= (ready | closed) & ~({1'b0, accept} << desc_bank);
            next_bank <= nbank_n;
            if (accept) begin
                desc_bank <= ~desc_bank;
                post_bank <= desc_bank;
            end
        end
    end

    // Per bank: stage 1 registers the run to store (the beat's line is in bank ev_bank, the cut line
    // in the other one); stage 2 counts and writes. A bank's counter is
    // cleared when the post-frame stage releases it.
    wire [1:0] cur = {ev_bank, ~ev_bank};
    genvar k;
    generate
        for (k = 0; k < 2; k = k + 1) begin : bk
            reg             wr;
            reg [YW+2*XW-1:0] run;
            always @(posedge clk) begin
                if (rst)
                    wr <= 1'b0;
                else
                    wr <= cur[k] ? wr_cur : wr_cut;
                run <= cur[k] ? {ev_y, xb_n, xa_n} : {ev_cut_y, xb, xa};
            end

            reg  [RW-1:0] n_runs, n_next;                 // n_next = n_runs + 1
            reg           room, full;
            reg  [YW-1:0] y_f;
            wire          store = wr & room;
            wire [RW-1:0] after = store ? n_next : n_runs;
            always @(posedge clk) begin
                if (rst || released[k]) begin
                    n_runs <= {RW{1'b0}};
                    n_next <= {{(RW - 1){1'b0}}, 1'b1};
                    room   <= 1'b1;
                    full   <= 1'b0;
                    y_f    <= {YW{1'b0}};
                end else begin
                    n_runs <= after;
                    if (store) n_next <= n_next + 1'b1;
                    room   <= room & ~(store & (n_runs == LAST));
                    full   <= full | (wr & ~room);
                    if (wr & ~room & ~full) y_f <= run[2 * XW +: YW];
                end
            end

            wire [YW+2*XW-1:0] q_run;
            sdp_ram #(.DEPTH(MAX_RUNS), .DW(YW + 2 * XW), .SINGLE(1)) run_ram (
                .clk(clk), .we(store), .waddr(n_runs[AW-1:0]), .wdata(run),
                .raddr(rd_addr[AW-1:0]), .rdata(q_run));
        end
        if (RW > AW) begin : idx_msb
            wire unused = &{1'b0, rd_addr[RW-1]};                   // run indices are < MAX_RUNS
        end
    endgenerate

    assign rd_data     = post_bank ? bk[1].q_run : bk[0].q_run;
    assign desc_n_runs = desc_bank ? bk[1].n_runs : bk[0].n_runs;
    assign desc_full   = desc_bank ? bk[1].full : bk[0].full;
    assign desc_y_f    = desc_bank ? bk[1].y_f : bk[0].y_f;
endmodule
`default_nettype wire
