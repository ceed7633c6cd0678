// SPDX-License-Identifier: Apache-2.0
// Generated from reference/lirs/fixed/layout.toml by lirs.fixed.gen_layout; do not edit.
`ifndef LIRS_LAYOUT_VH
`define LIRS_LAYOUT_VH

`define LIRS_LAYOUT_VERSION 3
`define LIRS_RECORD_WORDS 36

`define LIRS_FLAG_EMPTY 0  // the frame keeps no part: its one record has every derived field 0
`define LIRS_FLAG_TOO_SMALL 1  // part area below MIN_AREA
`define LIRS_FLAG_BORDER 2  // bounding box touches the frame edge
`define LIRS_FLAG_CENTROSYMMETRIC 3  // 180-degree self-overlap >= CS_THR: direction is the axis only (ambiguous by 180 degrees)
`define LIRS_FLAG_ISOTROPIC 4  // inertia isotropic within ISO_THR: the axis is ill-conditioned
`define LIRS_FLAG_NO_SPLIT 5  // no candidate line gave sides differing by more than EQ_THR: direction is the axis only
`define LIRS_FLAG_TABLE_FULL 6  // the part reaches the line where the line table overflowed, so it may have lost pixels: overlap and split not evaluated, direction is the axis only
`define LIRS_FLAG_BAD_LINE 7  // a line shorter or longer than the first line of the frame
`define LIRS_FLAG_NO_SOF 8  // beats outside any frame were dropped since the previous record
`define LIRS_FLAG_OVERSIZE 9  // frame wider than MAX_W or taller than MAX_H: the excess was dropped
`define LIRS_FLAG_TRUNCATED 10  // start of frame arrived before FRAME_H lines were complete
`define LIRS_FLAG_PARTS_FULL 11  // the frame held more than MAX_PARTS parts: the later ones were dropped (parts_dropped)
`define LIRS_FLAG_RUNS_FULL 12  // the frame had more than MAX_RUNS runs: the parts after the line table's last run are not seen
`define LIRS_FLAG_REMC_RANGE 13  // REMC on, but the part lies where the correction leaves its range (w < 1/4, or |e| > 1/8 across the part): the part is measured uncorrected

`define LIRS_REG_CTRL 8'h00  // rw: bit 0 POLARITY: 0 part = (g >= THRESHOLD), 1 part = (g < THRESHOLD)
`define LIRS_REG_CTRL_RESET 32'h0
`define LIRS_REG_CTRL_WIDTH 1
`define LIRS_REG_THRESHOLD 8'h04  // rw: binarisation threshold
`define LIRS_REG_THRESHOLD_RESET 32'h80
`define LIRS_REG_THRESHOLD_WIDTH 8
`define LIRS_REG_FRAME_H 8'h08  // rw: lines per frame; 0: a frame ends at the next start of frame
`define LIRS_REG_FRAME_H_RESET 32'h0
`define LIRS_REG_FRAME_H_WIDTH 16
`define LIRS_REG_ALPHA 8'h0C  // rw: deviation angle between candidate lines, binary angle (2^24 per turn)
`define LIRS_REG_ALPHA_RESET 32'h400000
`define LIRS_REG_ALPHA_WIDTH 24
`define LIRS_REG_ITER_LIMIT 8'h10  // rw: candidate lines tried, clamped to 1..N_LINES
`define LIRS_REG_ITER_LIMIT_RESET 32'h2
`define LIRS_REG_ITER_LIMIT_WIDTH 8
`define LIRS_REG_EQ_THR 8'h14  // rw: sides unequal when |NP - NQ| * 2^16 > EQ_THR * N
`define LIRS_REG_EQ_THR_RESET 32'h28F
`define LIRS_REG_EQ_THR_WIDTH 17
`define LIRS_REG_CS_THR 8'h18  // rw: centrosymmetric when overlap * 2^16 >= CS_THR * N
`define LIRS_REG_CS_THR_RESET 32'hF333
`define LIRS_REG_CS_THR_WIDTH 17
`define LIRS_REG_ISO_THR 8'h1C  // rw: isotropic when anisotropy * 2^16 <= ISO_THR (see SPEC.md, axis_angle)
`define LIRS_REG_ISO_THR_RESET 32'hCCD
`define LIRS_REG_ISO_THR_WIDTH 17
`define LIRS_REG_MIN_AREA 8'h20  // rw: too_small when N < MIN_AREA
`define LIRS_REG_MIN_AREA_RESET 32'h7D0
`define LIRS_REG_MIN_AREA_WIDTH 32
`define LIRS_REG_REF_ANGLE 8'h24  // rw: direction of the reference pose, binary angle
`define LIRS_REG_REF_ANGLE_RESET 32'h0
`define LIRS_REG_REF_ANGLE_WIDTH 24
`define LIRS_REG_MIN_BLOB 8'h28  // rw: parts of fewer pixels are specks: dropped and counted
`define LIRS_REG_MIN_BLOB_RESET 32'h10
`define LIRS_REG_MIN_BLOB_WIDTH 16
`define LIRS_REG_ID 8'h40  // ro: reads 'LIRS'
`define LIRS_REG_ID_RESET 32'h4C495253
`define LIRS_REG_ID_WIDTH 32
`define LIRS_REG_CONFIG 8'h44  // ro: [3:0] XW, [7:4] YW, [12:8] RW, [19:16] N_LINES, [31:24] layout version
`define LIRS_REG_CONFIG_RESET 32'h0
`define LIRS_REG_CONFIG_WIDTH 32
`define LIRS_REG_FRAMES 8'h48  // ro: records emitted since reset
`define LIRS_REG_FRAMES_RESET 32'h0
`define LIRS_REG_FRAMES_WIDTH 32
`define LIRS_REG_DROPPED 8'h4C  // ro: beats dropped outside any frame since reset
`define LIRS_REG_DROPPED_RESET 32'h0
`define LIRS_REG_DROPPED_WIDTH 32
`define LIRS_REG_STATUS 8'h50  // ro: bit 0 a frame is streaming, bit 1 the post-frame engine is busy
`define LIRS_REG_STATUS_RESET 32'h0
`define LIRS_REG_STATUS_WIDTH 2
`define LIRS_REG_CAPACITY 8'h54  // ro: [7:0] MAX_PARTS, [8] REMC, [31:16] MAX_RUNS
`define LIRS_REG_CAPACITY_RESET 32'h0
`define LIRS_REG_CAPACITY_WIDTH 32
`define LIRS_REG_REMC_A11 8'h60  // rw, REMC builds only: REMC coefficient a11, signed, in units of 2^-28
`define LIRS_REG_REMC_A11_RESET 32'h10000000
`define LIRS_REG_REMC_A11_WIDTH 32
`define LIRS_REG_REMC_A12 8'h64  // rw, REMC builds only: REMC coefficient a12, signed, in units of 2^-28
`define LIRS_REG_REMC_A12_RESET 32'h0
`define LIRS_REG_REMC_A12_WIDTH 32
`define LIRS_REG_REMC_A13 8'h68  // rw, REMC builds only: REMC coefficient a13, signed, in units of 2^-12 pixel
`define LIRS_REG_REMC_A13_RESET 32'h0
`define LIRS_REG_REMC_A13_WIDTH 32
`define LIRS_REG_REMC_A21 8'h6C  // rw, REMC builds only: REMC coefficient a21, signed, in units of 2^-28
`define LIRS_REG_REMC_A21_RESET 32'h0
`define LIRS_REG_REMC_A21_WIDTH 32
`define LIRS_REG_REMC_A22 8'h70  // rw, REMC builds only: REMC coefficient a22, signed, in units of 2^-28
`define LIRS_REG_REMC_A22_RESET 32'h10000000
`define LIRS_REG_REMC_A22_WIDTH 32
`define LIRS_REG_REMC_A23 8'h74  // rw, REMC builds only: REMC coefficient a23, signed, in units of 2^-12 pixel
`define LIRS_REG_REMC_A23_RESET 32'h0
`define LIRS_REG_REMC_A23_WIDTH 32
`define LIRS_REG_REMC_A31 8'h78  // rw, REMC builds only: REMC coefficient a31, signed, in units of 2^-40 per pixel
`define LIRS_REG_REMC_A31_RESET 32'h0
`define LIRS_REG_REMC_A31_WIDTH 32
`define LIRS_REG_REMC_A32 8'h7C  // rw, REMC builds only: REMC coefficient a32, signed, in units of 2^-40 per pixel
`define LIRS_REG_REMC_A32_RESET 32'h0
`define LIRS_REG_REMC_A32_WIDTH 32

`define LIRS_FIELD_FLAGS_WORD 0
`define LIRS_FIELD_FLAGS_LSB 0
`define LIRS_FIELD_FLAGS_WIDTH 16
`define LIRS_FIELD_FRAME_ID_WORD 0
`define LIRS_FIELD_FRAME_ID_LSB 16
`define LIRS_FIELD_FRAME_ID_WIDTH 16
`define LIRS_FIELD_WIDTH_WORD 1
`define LIRS_FIELD_WIDTH_LSB 0
`define LIRS_FIELD_WIDTH_WIDTH 16
`define LIRS_FIELD_HEIGHT_WORD 1
`define LIRS_FIELD_HEIGHT_LSB 16
`define LIRS_FIELD_HEIGHT_WIDTH 16
`define LIRS_FIELD_N_USED_WORD 2
`define LIRS_FIELD_N_USED_LSB 0
`define LIRS_FIELD_N_USED_WIDTH 8
`define LIRS_FIELD_N_RUNS_WORD 2
`define LIRS_FIELD_N_RUNS_LSB 16
`define LIRS_FIELD_N_RUNS_WIDTH 16
`define LIRS_FIELD_M00_WORD 3
`define LIRS_FIELD_M00_LSB 0
`define LIRS_FIELD_M00_WIDTH 64
`define LIRS_FIELD_M10_WORD 5
`define LIRS_FIELD_M10_LSB 0
`define LIRS_FIELD_M10_WIDTH 64
`define LIRS_FIELD_M01_WORD 7
`define LIRS_FIELD_M01_LSB 0
`define LIRS_FIELD_M01_WIDTH 64
`define LIRS_FIELD_M20_WORD 9
`define LIRS_FIELD_M20_LSB 0
`define LIRS_FIELD_M20_WIDTH 64
`define LIRS_FIELD_M11_WORD 11
`define LIRS_FIELD_M11_LSB 0
`define LIRS_FIELD_M11_WIDTH 64
`define LIRS_FIELD_M02_WORD 13
`define LIRS_FIELD_M02_LSB 0
`define LIRS_FIELD_M02_WIDTH 64
`define LIRS_FIELD_M30_WORD 15
`define LIRS_FIELD_M30_LSB 0
`define LIRS_FIELD_M30_WIDTH 64
`define LIRS_FIELD_M21_WORD 17
`define LIRS_FIELD_M21_LSB 0
`define LIRS_FIELD_M21_WIDTH 64
`define LIRS_FIELD_M12_WORD 19
`define LIRS_FIELD_M12_LSB 0
`define LIRS_FIELD_M12_WIDTH 64
`define LIRS_FIELD_M03_WORD 21
`define LIRS_FIELD_M03_LSB 0
`define LIRS_FIELD_M03_WIDTH 64
`define LIRS_FIELD_XMIN_WORD 23
`define LIRS_FIELD_XMIN_LSB 0
`define LIRS_FIELD_XMIN_WIDTH 16
`define LIRS_FIELD_XMAX_WORD 23
`define LIRS_FIELD_XMAX_LSB 16
`define LIRS_FIELD_XMAX_WIDTH 16
`define LIRS_FIELD_YMIN_WORD 24
`define LIRS_FIELD_YMIN_LSB 0
`define LIRS_FIELD_YMIN_WIDTH 16
`define LIRS_FIELD_YMAX_WORD 24
`define LIRS_FIELD_YMAX_LSB 16
`define LIRS_FIELD_YMAX_WIDTH 16
`define LIRS_FIELD_XC_WORD 25
`define LIRS_FIELD_XC_LSB 0
`define LIRS_FIELD_XC_WIDTH 32
`define LIRS_FIELD_YC_WORD 26
`define LIRS_FIELD_YC_LSB 0
`define LIRS_FIELD_YC_WIDTH 32
`define LIRS_FIELD_AXIS_WORD 27
`define LIRS_FIELD_AXIS_LSB 0
`define LIRS_FIELD_AXIS_WIDTH 24
`define LIRS_FIELD_DIRECTION_WORD 28
`define LIRS_FIELD_DIRECTION_LSB 0
`define LIRS_FIELD_DIRECTION_WIDTH 24
`define LIRS_FIELD_ROTATION_WORD 29
`define LIRS_FIELD_ROTATION_LSB 0
`define LIRS_FIELD_ROTATION_WIDTH 24
`define LIRS_FIELD_C21_WORD 30
`define LIRS_FIELD_C21_LSB 0
`define LIRS_FIELD_C21_WIDTH 24
`define LIRS_FIELD_OVERLAP_WORD 31
`define LIRS_FIELD_OVERLAP_LSB 0
`define LIRS_FIELD_OVERLAP_WIDTH 32
`define LIRS_FIELD_AREA_SMALL_WORD 32
`define LIRS_FIELD_AREA_SMALL_LSB 0
`define LIRS_FIELD_AREA_SMALL_WIDTH 32
`define LIRS_FIELD_AREA_LARGE_WORD 33
`define LIRS_FIELD_AREA_LARGE_LSB 0
`define LIRS_FIELD_AREA_LARGE_WIDTH 32
`define LIRS_FIELD_PART_WORD 34
`define LIRS_FIELD_PART_LSB 0
`define LIRS_FIELD_PART_WIDTH 8
`define LIRS_FIELD_PARTS_WORD 34
`define LIRS_FIELD_PARTS_LSB 16
`define LIRS_FIELD_PARTS_WIDTH 8
`define LIRS_FIELD_SPECKS_WORD 35
`define LIRS_FIELD_SPECKS_LSB 0
`define LIRS_FIELD_SPECKS_WIDTH 16
`define LIRS_FIELD_PARTS_DROPPED_WORD 35
`define LIRS_FIELD_PARTS_DROPPED_LSB 16
`define LIRS_FIELD_PARTS_DROPPED_WIDTH 16

`endif
