`default_nettype none
`include "lirs_layout.vh"
// result_pack (SPEC 4.9, 6.2): writes the 34 record words (rec, word 0 in the low bits; held by the
// caller while writing) into a 64-word buffer, one per cycle, and streams them out on AXI4-Stream with
// tlast on the last word. Any tready pattern: the buffer's registered read is the output register.
// A word is selected into a register (pw, pd) and written one cycle later: the 34-way selection
// and the buffer's write port do not fit one cycle together.
// The words from the direction on (TAIL) wait for tail_ok, so that the head of a record leaves while
// the direction is still being computed. ready: a record can be started (writer idle, room for it).
module result_pack (
    input  wire                              clk,
    input  wire                              rst,
    input  wire                              start,
    input  wire [32*`LIRS_RECORD_WORDS-1:0]  rec,
    input  wire                              tail_ok,
    output wire                              ready,
    output wire                              writing,
    output wire                              busy,
    output wire [31:0]                       m_axis_tdata,
    output wire                              m_axis_tvalid,
    input  wire                              m_axis_tready,
    output wire                              m_axis_tlast
);
    localparam NWORDS = `LIRS_RECORD_WORDS;
    localparam [5:0] LAST = NWORDS - 1;
    localparam [5:0] TAIL = `LIRS_FIELD_DIRECTION_WORD;
    localparam [6:0] ROOM = 64 - NWORDS;

    // ECP5: distributed RAM read into a fabric register, so tdata and tlast leave the core from a
    // flip-flop, not 5.8 ns after the clock from a block RAM (iCE40 has no distributed RAM)
`ifdef LIRS_ECP5
    (* ram_style = "distributed" *)
`endif
    reg  [32:0] mem [0:63];              // {tlast, word}
    reg  [5:0]  wp, rp, wi;
    reg  [6:0]  n;                       // words in mem
    reg         wr, pw, out_v;
    reg  [32:0] pd, out_d;
    wire        rd = (n != 7'd0) && (!out_v || m_axis_tready);
    wire        wgo = wr && (wi < TAIL || tail_ok);

    always @(posedge clk) begin
        if (rst) begin
            wr    <= 1'b0;
            pw    <= 1'b0;
            wp    <= 6'd0;
            rp    <= 6'd0;
            n     <= 7'd0;
            out_v <= 1'b0;
        end else begin
            if (start && ready) begin
                wr <= 1'b1;
                wi <= 6'd0;
            end else if (wgo) begin
                wi <= wi + 6'd1;
                if (wi == LAST) wr <= 1'b0;
            end
            pw    <= wgo;
            if (pw) wp <= wp + 6'd1;
            if (rd) rp <= rp + 6'd1;
            n     <= n + {6'd0, pw} - {6'd0, rd};
            out_v <= rd || (out_v && !m_axis_tready);
        end
        if (wgo) pd <= {wi == LAST, rec[32 * wi +: 32]};
        if (pw) mem[wp] <= pd;
        if (rd) out_d <= mem[rp];
    end

    assign ready         = !wr && !pw && (n <= ROOM);
    assign writing       = wr;
    assign busy          = wr || pw || (n != 7'd0) || out_v;
    assign m_axis_tdata  = out_d[31:0];
    assign m_axis_tlast  = out_d[32];
    assign m_axis_tvalid = out_v;
`ifdef FORMAL
    // Record stream properties (SymbiYosys, rtl/formal/result_pack.sby): AXI4-Stream master rules;
    // every record is NWORDS words with tlast on the last only, each word leaves as it was written
    // and in its place; records out = records started. Words are counted by their index in the
    // record (f_ow); one word chosen by the solver is followed from its write to its output, so the
    // properties proved for it hold for every word.
    reg f_past = 1'b0;
    always @(posedge clk) f_past <= 1'b1;
`ifdef F_RESULT_PACK_TOP
    always @(*) if (!f_past) assume(rst);
`endif
    wire       f_out = m_axis_tvalid && m_axis_tready;
    reg  [5:0] f_ow;                          // index of the next word to leave
    reg  [2:0] f_recs;                        // records started and not yet out completely
    always @(posedge clk)
        if (rst) begin
            f_ow   <= 6'd0;
            f_recs <= 3'd0;
        end else begin
            if (f_out) f_ow <= (f_ow == LAST) ? 6'd0 : f_ow + 6'd1;
            f_recs <= f_recs + (start && ready) - (f_out && f_ow == LAST);
        end
    function [7:0] f_mod(input [7:0] v);      // v % NWORDS for v < 3 NWORDS
        f_mod = (v >= 2 * NWORDS) ? v - 2 * NWORDS : (v >= NWORDS) ? v - NWORDS : v;
    endfunction

    // the words in flight (selected, buffer, output register) continue the record at f_ow up to wi
    wire [5:0] f_wnext = wr ? wi : 6'd0;      // index of the next word to be written
    wire [7:0] f_end   = {2'd0, f_ow} + {1'b0, n} + {7'd0, out_v} + {7'd0, pw};
    always @(*) if (f_past && !rst) begin
        assert(n + {6'd0, pw} <= 7'd64);
        assert(wp - rp == n[5:0]);
        assert(!wr || wi <= LAST);
        assert(!wr || n + {6'd0, pw} <= ROOM + {1'b0, wi});    // the record being written fits
        assert(f_ow <= LAST);
        assert(f_mod(f_end) == {2'd0, f_wnext});
        assert(f_recs == {2'd0, wr} + (f_end >= NWORDS) + (f_end >= 2 * NWORDS));
        if (ready) assert(!wr);
    end

    always @(posedge clk) if (f_past && !$past(rst) && !rst && $past(m_axis_tvalid && !m_axis_tready))
        assert(m_axis_tvalid && $stable(m_axis_tdata) && $stable(m_axis_tlast));

    // the chosen word, selected as {wi == LAST, rec word wi}, leaves unchanged as word wi of its record
    (* anyseq *) reg f_pick;
    reg        f_tp, f_tv, f_to;              // the word is in pd / in mem / in the output register
    reg [5:0]  f_ta, f_ti;
    reg [31:0] f_td;
    always @(posedge clk)
        if (rst) begin
            f_tp <= 1'b0;
            f_tv <= 1'b0;
            f_to <= 1'b0;
        end else begin
            if (wgo && f_pick && !f_tp && !f_tv && !f_to) begin
                f_tp <= 1'b1;
                f_ti <= wi;
                f_td <= rec[32 * wi +: 32];
            end
            if (f_tp) begin
                f_tp <= 1'b0;
                f_tv <= 1'b1;
                f_ta <= wp;
            end
            if (f_tv && rd && rp == f_ta) begin
                f_tv <= 1'b0;
                f_to <= 1'b1;
            end
            if (f_to && f_out) f_to <= 1'b0;
        end
    wire [5:0] f_tpos = f_ta - rp;            // its place in the buffer, 0 = oldest
    always @(*) if (f_past && !rst) begin
        assert(f_tp + f_tv + f_to <= 2'd1);
        if (f_tp) begin
            assert(pw && pd == {f_ti == LAST, f_td} && f_ti <= LAST);
            assert(f_mod({2'd0, f_ow} + {7'd0, out_v} + {1'b0, n}) == {2'd0, f_ti});
        end
        if (f_tv) begin
            assert({1'b0, f_tpos} < n && f_ti <= LAST);
            assert(mem[f_ta] == {f_ti == LAST, f_td});
            assert(f_mod({2'd0, f_ow} + {7'd0, out_v} + {2'd0, f_tpos}) == {2'd0, f_ti});
        end
        if (f_to) assert(m_axis_tvalid && f_ow == f_ti && m_axis_tlast == (f_ti == LAST) && m_axis_tdata == f_td);
    end

    // a record leaves under backpressure while the next one is started (the cover task fixes the word
    // values, which only the data properties above need, so that the solver reaches the depth quickly)
`ifdef F_RESULT_PACK_CVR
    always @(*) assume(rec == {(32 * NWORDS){1'b0}});
`endif
    reg [1:0] f_nrec;
    always @(posedge clk)
        if (rst) f_nrec <= 2'd0;
        else if (f_out && m_axis_tlast && f_nrec != 2'd3) f_nrec <= f_nrec + 2'd1;
    always @(posedge clk) if (f_past && !rst)
        cover(f_nrec == 2'd1 && f_recs == 3'd1 && $past(m_axis_tvalid && !m_axis_tready, 5));
`endif
endmodule
`default_nettype wire
