# SPDX-License-Identifier: Apache-2.0
# Vitis HLS: C simulation, C synthesis, C/RTL co-simulation and IP export of lirs_core.
#
#   cd hls && vitis_hls -f lirs_hls.tcl
#
# Environment (all optional):
#   LIRS_PART     FPGA part            (default xczu7ev-ffvc1156-2-e, Zynq UltraScale+; e.g. xc7z020clg400-1)
#   LIRS_VEC      golden-vector case   (default ../build/hls/vectors/fault_tiny_frames.vec: `make -C hls csim`
#                                       or `lirs vectors ../build/hls/vectors` writes it)
#   LIRS_DEFINES  parameter overrides  (e.g. "-DLIRS_MAX_W=1024 -DLIRS_MAX_H=1024"; "-DLIRS_REMC=1" the REMC
#                                       build, with LIRS_VEC a case of ../build/hls/remc/vectors)
# The project goes to ../build/hls/vitis.

proc env_or {name default} {
    if {[info exists ::env($name)]} { return $::env($name) }
    return $default
}

set here    [file dirname [file normalize [info script]]]
set part    [env_or LIRS_PART xczu7ev-ffvc1156-2-e]
set vec     [file normalize [env_or LIRS_VEC $here/../build/hls/vectors/fault_tiny_frames.vec]]
set cflags  "-std=c++14 -I$here [env_or LIRS_DEFINES {}]"

file mkdir $here/../build/hls
cd $here/../build/hls
open_project -reset vitis
set_top lirs_core
foreach src {lirs_core.cpp lirs_stream.cpp lirs_parts.cpp lirs_post.cpp lirs_remc.cpp} {
    add_files $here/$src -cflags $cflags
}
add_files -tb $here/lirs_tb.cpp -cflags $cflags
open_solution -reset solution1 -flow_target vivado
set_part $part
create_clock -period 150MHz -name default

# The testbench checks every record of the case against the golden model's (exit status 1 on a mismatch).
csim_design -argv "--check $vec"
csynth_design
cosim_design -argv "--check $vec" -rtl verilog
export_design -format ip_catalog
exit
