# SPDX-License-Identifier: Apache-2.0
# C simulation of the HLS core with g++ and the Xilinx ap_types headers.
#   make -C hls                  build ../build/hls/lirs_hls (REMC=1: the REMC build, ../build/hls/remc/lirs_hls)
#   make -C hls csim [VEC=dir]   check every case in dir (default: the quick suite, REMC=1: the REMC suite,
#                                written by `lirs vectors`)
#   make -C hls MAX_W=... MAX_H=... MAX_RUNS=... N_LINES=... MAX_PARTS=... REMC=0|1 BUILD=dir   another build
# AP_TYPES: the ap_types bundled with hls4ml, or a Vitis installation's include directory.
PYTHON   ?= ../.venv/bin/python
LIRS     ?= ../.venv/bin/lirs
AP_TYPES ?= $(shell $(PYTHON) -c "import importlib.util as u; print(u.find_spec('hls4ml').submodule_search_locations[0])")/templates/vivado/ap_types
MAX_W    ?= 2048
MAX_H    ?= 2048
MAX_RUNS ?= 4096
N_LINES  ?= 2
MAX_PARTS ?= 16
REMC     ?= 0
BUILD    ?= ../build/hls$(if $(filter 1,$(REMC)),/remc)
SUITE    := $(BUILD)/vectors
VEC      ?= $(SUITE)
CXX      ?= g++
CXXFLAGS ?= -O2
PARAMS   := -DLIRS_MAX_W=$(MAX_W) -DLIRS_MAX_H=$(MAX_H) -DLIRS_MAX_RUNS=$(MAX_RUNS) -DLIRS_N_LINES=$(N_LINES) \
            -DLIRS_MAX_PARTS=$(MAX_PARTS)

SRC  := lirs_core.cpp lirs_stream.cpp lirs_parts.cpp lirs_post.cpp lirs_remc.cpp lirs_tb.cpp
HDR  := $(wildcard *.h)
BIN  := $(BUILD)/lirs_hls

.PHONY: all csim clean
all: $(BIN)

# The ap_types constructors read their value before setting it, so g++'s (maybe-)uninitialized warnings
# fire on every ap_int copy; labels name the loops for Vitis.
WARN := -Wall -Wno-unknown-pragmas -Wno-unused-label -Wno-uninitialized -Wno-maybe-uninitialized

# Built under a temporary name and renamed, so that concurrent builds never run a half-written binary.
$(BIN): $(SRC) $(HDR) Makefile
	@test -f "$(AP_TYPES)/ap_int.h" || { echo "AP_TYPES=$(AP_TYPES) holds no ap_int.h"; exit 1; }
	@mkdir -p $(BUILD)
	$(CXX) -std=c++14 $(CXXFLAGS) $(WARN) -I. -isystem "$(AP_TYPES)" $(PARAMS) -DLIRS_REMC=$(REMC) \
		$(SRC) -o $@.tmp$$$$ && mv -f $@.tmp$$$$ $@

# The default suite (the REMC suite for the REMC build) is rewritten whenever the golden model (or
# anything it imports) changes.
MODEL := $(wildcard ../reference/lirs/*.py ../reference/lirs/fixed/*.py ../reference/lirs/fixed/*.toml)

$(SUITE)/written: $(MODEL)
	rm -rf $(SUITE)
	$(LIRS) vectors $(SUITE) --suite $(if $(filter 1,$(REMC)),remc,quick)
	touch $@

csim: $(BIN) $(if $(filter $(SUITE),$(VEC)),$(SUITE)/written)
	@mkdir -p $(BUILD)/csim
	@pass=0; fail=0; for v in $(VEC)/*.vec; do \
		if $(BIN) --check $$v > $(BUILD)/csim/$$(basename $$v .vec).records; then pass=$$((pass+1)); \
		else fail=$$((fail+1)); fi; done; \
	echo "csim (REMC = $(REMC)): $$pass cases pass, $$fail fail"; test $$fail -eq 0

clean:
	rm -rf $(BUILD)
