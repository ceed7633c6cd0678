// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// result_pack (SPEC 4.9, 6.2): the record buffer and the AXI4-Stream record output.
//
// Two record buffers. The post-frame engine writes the record's 16-bit halves into the write buffer;
// send hands that buffer to the output and the engine continues in the other one, which send_ok
// guarantees is free (no record is ever overwritten or sent twice). The output streams each sent
// buffer as RECORD_WORDS words, tlast on the last; tdata and tlast hold while tvalid && !tready.
module result_pack (
    input  wire        clk,
    input  wire        rst,
    input  wire        wr_en,
    input  wire [6:0]  wr_half,                        // half-word of the record, 0 .. 2 RECORD_WORDS - 1
    input  wire [15:0] wr_data,
    input  wire        send,                           // the write buffer holds a complete record
    output wire        send_ok,                        // a send may come: the other buffer is free
    output wire        busy,                           // a record waits or leaves
    output reg  [31:0] m_axis_tdata,
    output reg         m_axis_tvalid,
    input  wire        m_axis_tready,
    output reg         m_axis_tlast
);
`include "lirs_layout.vh"
    localparam [5:0] LAST = `LIRS_RECORD_WORDS - 1;

    reg  [1:0] full;                                   // per buffer: a record waits for the output
    reg        wb, rb;                                 // the engine's buffer, the output's buffer
    reg  [5:0] word;                                   // the next word the output reads
    reg  [1:0] rd_pipe;                                // a word read in flight (two cycles)
    wire [15:0] lo, hi;
    wire        rd = full[rb] && !rd_pipe[0] && !rd_pipe[1] && (!m_axis_tvalid || m_axis_tready);
    sdp_ram #(.DEPTH(128), .DW(16)) u_lo (
        .clk(clk), .we(wr_en && !wr_half[0]), .waddr({wb, wr_half[6:1]}), .wdata(wr_data),
        .raddr({rb, word}), .rdata(lo));
    sdp_ram #(.DEPTH(128), .DW(16)) u_hi (
        .clk(clk), .we(wr_en && wr_half[0]), .waddr({wb, wr_half[6:1]}), .wdata(wr_data),
        .raddr({rb, word}), .rdata(hi));

    assign send_ok = !full[~wb];
    assign busy    = full != 2'b00;

    always @(posedge clk) begin
        if (rst) begin
            rd_pipe       <= 2'b00;                    // a read in flight dies with a reset of any length
            full          <= 2'b00;
            wb            <= 1'b0;
            rb            <= 1'b0;
            word          <= 6'd0;
            m_axis_tvalid <= 1'b0;
            m_axis_tlast  <= 1'b0;
        end else begin
            rd_pipe <= {rd_pipe[0], rd};
            if (send) begin
                full[wb] <= 1'b1;
                wb       <= ~wb;
            end
            if (m_axis_tvalid && m_axis_tready) m_axis_tvalid <= 1'b0;
            if (rd_pipe[1]) begin
                m_axis_tdata  <= {hi, lo};
                m_axis_tvalid <= 1'b1;
                m_axis_tlast  <= (word == LAST);
                if (word == LAST) begin                // the buffer is sent
                    full[rb] <= 1'b0;
                    rb       <= ~rb;
                    word     <= 6'd0;
                end else begin
                    word <= word + 6'd1;
                end
            end
        end
    end
endmodule
`default_nettype wire
