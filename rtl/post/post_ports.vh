// SPDX-License-Identifier: Apache-2.0
// Generated from rtl/post/post_frame.lst by python -m lirs.program; do not edit.
// The post-frame engine's address map (lirs/program/ports.py), in limbs of 16 bits: the
// ports, and the register-file variables take_part loads and table_walk works on.
/* verilator lint_off UNUSEDPARAM */
localparam PIN_DESC_FRAME_ID = 0, PIN_DESC_FRAME_ID_LIMBS = 1;  // 16 bits
localparam PIN_DESC_FLAGS = 1, PIN_DESC_FLAGS_LIMBS = 1;  // 16 bits
localparam PIN_DESC_WIDTH = 2, PIN_DESC_WIDTH_LIMBS = 1;  // 16 bits
localparam PIN_DESC_HEIGHT = 3, PIN_DESC_HEIGHT_LIMBS = 1;  // 16 bits
localparam PIN_DESC_N_LINES = 4, PIN_DESC_N_LINES_LIMBS = 1;  // 4 bits
localparam PIN_DESC_CENT_W = 5, PIN_DESC_CENT_W_LIMBS = 1;  // 5 bits
localparam PIN_DESC_ALPHA = 70, PIN_DESC_ALPHA_LIMBS = 2;  // 24 bits
localparam PIN_DESC_ITER_LIMIT = 72, PIN_DESC_ITER_LIMIT_LIMBS = 1;  // 8 bits
localparam PIN_DESC_EQ_THR = 74, PIN_DESC_EQ_THR_LIMBS = 2;  // 17 bits
localparam PIN_DESC_CS_THR = 76, PIN_DESC_CS_THR_LIMBS = 2;  // 17 bits
localparam PIN_DESC_ISO_THR = 78, PIN_DESC_ISO_THR_LIMBS = 2;  // 17 bits
localparam PIN_DESC_MIN_AREA = 80, PIN_DESC_MIN_AREA_LIMBS = 2;  // 32 bits
localparam PIN_DESC_REF_ANGLE = 82, PIN_DESC_REF_ANGLE_LIMBS = 2;  // 24 bits
localparam PIN_DESC_MIN_BLOB = 84, PIN_DESC_MIN_BLOB_LIMBS = 1;  // 16 bits
localparam PIN_DESC_REMC_A11 = 112, PIN_DESC_REMC_A11_LIMBS = 2;  // 32 bits
localparam PIN_DESC_REMC_A12 = 114, PIN_DESC_REMC_A12_LIMBS = 2;  // 32 bits
localparam PIN_DESC_REMC_A13 = 116, PIN_DESC_REMC_A13_LIMBS = 2;  // 32 bits
localparam PIN_DESC_REMC_A21 = 118, PIN_DESC_REMC_A21_LIMBS = 2;  // 32 bits
localparam PIN_DESC_REMC_A22 = 120, PIN_DESC_REMC_A22_LIMBS = 2;  // 32 bits
localparam PIN_DESC_REMC_A23 = 122, PIN_DESC_REMC_A23_LIMBS = 2;  // 32 bits
localparam PIN_DESC_REMC_A31 = 124, PIN_DESC_REMC_A31_LIMBS = 2;  // 32 bits
localparam PIN_DESC_REMC_A32 = 126, PIN_DESC_REMC_A32_LIMBS = 2;  // 32 bits
localparam PIN_PART_PARTS = 8, PIN_PART_PARTS_LIMBS = 1;  // 8 bits
localparam PIN_PART_SPECKS = 9, PIN_PART_SPECKS_LIMBS = 1;  // 16 bits
localparam PIN_PART_PARTS_DROPPED = 10, PIN_PART_PARTS_DROPPED_LIMBS = 1;  // 16 bits
localparam POUT_REC_FLAGS = 0, POUT_REC_FLAGS_LIMBS = 1;  // 16 bits
localparam POUT_REC_FRAME_ID = 1, POUT_REC_FRAME_ID_LIMBS = 1;  // 16 bits
localparam POUT_REC_WIDTH = 2, POUT_REC_WIDTH_LIMBS = 1;  // 16 bits
localparam POUT_REC_HEIGHT = 3, POUT_REC_HEIGHT_LIMBS = 1;  // 16 bits
localparam POUT_REC_N_USED = 4, POUT_REC_N_USED_LIMBS = 1;  // 8 bits
localparam POUT_REC_N_RUNS = 5, POUT_REC_N_RUNS_LIMBS = 1;  // 16 bits
localparam POUT_REC_M00 = 6, POUT_REC_M00_LIMBS = 4;  // 64 bits
localparam POUT_REC_M10 = 10, POUT_REC_M10_LIMBS = 4;  // 64 bits
localparam POUT_REC_M01 = 14, POUT_REC_M01_LIMBS = 4;  // 64 bits
localparam POUT_REC_M20 = 18, POUT_REC_M20_LIMBS = 4;  // 64 bits
localparam POUT_REC_M11 = 22, POUT_REC_M11_LIMBS = 4;  // 64 bits
localparam POUT_REC_M02 = 26, POUT_REC_M02_LIMBS = 4;  // 64 bits
localparam POUT_REC_M30 = 30, POUT_REC_M30_LIMBS = 4;  // 64 bits
localparam POUT_REC_M21 = 34, POUT_REC_M21_LIMBS = 4;  // 64 bits
localparam POUT_REC_M12 = 38, POUT_REC_M12_LIMBS = 4;  // 64 bits
localparam POUT_REC_M03 = 42, POUT_REC_M03_LIMBS = 4;  // 64 bits
localparam POUT_REC_XMIN = 46, POUT_REC_XMIN_LIMBS = 1;  // 16 bits
localparam POUT_REC_XMAX = 47, POUT_REC_XMAX_LIMBS = 1;  // 16 bits
localparam POUT_REC_YMIN = 48, POUT_REC_YMIN_LIMBS = 1;  // 16 bits
localparam POUT_REC_YMAX = 49, POUT_REC_YMAX_LIMBS = 1;  // 16 bits
localparam POUT_REC_XC = 50, POUT_REC_XC_LIMBS = 2;  // 32 bits
localparam POUT_REC_YC = 52, POUT_REC_YC_LIMBS = 2;  // 32 bits
localparam POUT_REC_AXIS = 54, POUT_REC_AXIS_LIMBS = 2;  // 24 bits
localparam POUT_REC_DIRECTION = 56, POUT_REC_DIRECTION_LIMBS = 2;  // 24 bits
localparam POUT_REC_ROTATION = 58, POUT_REC_ROTATION_LIMBS = 2;  // 24 bits
localparam POUT_REC_C21 = 60, POUT_REC_C21_LIMBS = 2;  // 24 bits
localparam POUT_REC_OVERLAP = 62, POUT_REC_OVERLAP_LIMBS = 2;  // 32 bits
localparam POUT_REC_AREA_SMALL = 64, POUT_REC_AREA_SMALL_LIMBS = 2;  // 32 bits
localparam POUT_REC_AREA_LARGE = 66, POUT_REC_AREA_LARGE_LIMBS = 2;  // 32 bits
localparam POUT_REC_PART = 68, POUT_REC_PART_LIMBS = 1;  // 8 bits
localparam POUT_REC_PARTS = 69, POUT_REC_PARTS_LIMBS = 1;  // 8 bits
localparam POUT_REC_SPECKS = 70, POUT_REC_SPECKS_LIMBS = 1;  // 16 bits
localparam POUT_REC_PARTS_DROPPED = 71, POUT_REC_PARTS_DROPPED_LIMBS = 1;  // 16 bits
localparam PIN_DESC_LIMBS = 6, PIN_PAGE_BASE = 64;
localparam POUT_REC_HALVES = 72;
localparam V_N = 0, V_N_LIMBS = 2;
localparam V_M10 = 2, V_M10_LIMBS = 3;
localparam V_M01 = 5, V_M01_LIMBS = 3;
localparam V_M20X6 = 8, V_M20X6_LIMBS = 4;
localparam V_M11 = 12, V_M11_LIMBS = 4;
localparam V_M02 = 16, V_M02_LIMBS = 4;
localparam V_M30 = 20, V_M30_LIMBS = 4;
localparam V_M21X6 = 24, V_M21X6_LIMBS = 4;
localparam V_M12 = 28, V_M12_LIMBS = 4;
localparam V_M03 = 32, V_M03_LIMBS = 4;
localparam V_XMIN = 44, V_XMIN_LIMBS = 1;
localparam V_XMAX = 45, V_XMAX_LIMBS = 1;
localparam V_YMIN = 46, V_YMIN_LIMBS = 1;
localparam V_YMAX = 47, V_YMAX_LIMBS = 1;
localparam V_N_RUNS = 48, V_N_RUNS_LIMBS = 1;
localparam V_CUT = 49, V_CUT_LIMBS = 1;
localparam V_WALK_Q = 54, V_WALK_Q_LIMBS = 3;
localparam V_WALK_R = 57, V_WALK_R_LIMBS = 3;
localparam V_WALK_D = 60, V_WALK_D_LIMBS = 3;
localparam V_WALK_RC = 63, V_WALK_RC_LIMBS = 3;
localparam V_WALK_QC = 66, V_WALK_QC_LIMBS = 2;
localparam V_WALK_CX2 = 68, V_WALK_CX2_LIMBS = 1;
localparam V_WALK_CY2 = 69, V_WALK_CY2_LIMBS = 1;
localparam V_NP = 70, V_NP_LIMBS = 2;
localparam V_XP2 = 72, V_XP2_LIMBS = 3;
localparam V_YP = 75, V_YP_LIMBS = 3;
localparam V_NZ = 78, V_NZ_LIMBS = 1;
localparam V_XZ = 79, V_XZ_LIMBS = 2;
localparam V_YZ = 81, V_YZ_LIMBS = 2;
localparam V_OVERLAP = 83, V_OVERLAP_LIMBS = 2;
localparam V_RUN_Y = 138, V_RUN_Y_LIMBS = 1;
localparam V_RUN_XA = 139, V_RUN_XA_LIMBS = 1;
localparam V_RUN_XB = 140, V_RUN_XB_LIMBS = 1;
localparam V_RUN_MORE = 141, V_RUN_MORE_LIMBS = 1;
/* verilator lint_on UNUSEDPARAM */
