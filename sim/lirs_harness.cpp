// SPDX-License-Identifier: Apache-2.0
// Verilator harness of lirs_core: replays a golden-vector case (reference/lirs/fixed/vectors.py) at one
// beat per clock, writes the registers over AXI4-Lite at their beat positions, and prints every record.
//
//   lirs_rtl [--check] [--backpressure PERCENT] [--seed N] CASE.vec
//
// stdout: "record I W0 .. W35" (hex) and "latency I CYCLES" (from the beat that closes record I's frame
// to the record's last word). stderr: a summary with beats, cycles, input stalls and simulation speed.
// --check compares the records with the case's expected ones; exit 1 on any difference.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "Vlirs_core.h"
#include "lirs_vectors.h"
#include "verilated.h"

#ifndef LIRS_REMC
#define LIRS_REMC 0  // the core's REMC parameter (engine_rtl passes it with the others)
#endif

namespace {

using lirs_vec::Case;
using lirs_vec::Event;

const std::map<std::string, uint32_t> kRegs = {
    {"CTRL", LIRS_REG_CTRL},           {"THRESHOLD", LIRS_REG_THRESHOLD}, {"FRAME_H", LIRS_REG_FRAME_H},
    {"ALPHA", LIRS_REG_ALPHA},         {"ITER_LIMIT", LIRS_REG_ITER_LIMIT}, {"EQ_THR", LIRS_REG_EQ_THR},
    {"CS_THR", LIRS_REG_CS_THR},       {"ISO_THR", LIRS_REG_ISO_THR},     {"MIN_AREA", LIRS_REG_MIN_AREA},
    {"REF_ANGLE", LIRS_REG_REF_ANGLE},     {"MIN_BLOB", LIRS_REG_MIN_BLOB},
    {"REMC_A11", LIRS_REG_REMC_A11},   {"REMC_A12", LIRS_REG_REMC_A12},   {"REMC_A13", LIRS_REG_REMC_A13},
    {"REMC_A21", LIRS_REG_REMC_A21},   {"REMC_A22", LIRS_REG_REMC_A22},   {"REMC_A23", LIRS_REG_REMC_A23},
    {"REMC_A31", LIRS_REG_REMC_A31},   {"REMC_A32", LIRS_REG_REMC_A32},
};

[[noreturn]] void fail(const std::string& msg) {
    std::fprintf(stderr, "lirs_rtl: %s\n", msg.c_str());
    std::exit(2);
}

class Bench {
public:
    explicit Bench(int backpressure) : top_(new Vlirs_core), backpressure_(backpressure) {
        top_->clk = 0;
        idle_inputs();
        reset();
    }
    ~Bench() { top_->final(); }

    void reset() {
        top_->s_axis_video_tvalid = 0;
        top_->rst = 1;
        for (int i = 0; i < 4; ++i) tick();
        top_->rst = 0;
        tick();
    }

    void write(uint32_t addr, uint32_t value) {
        top_->s_axis_video_tvalid = 0;  // the stream pauses while the registers are written
        top_->s_axil_awaddr = addr;
        top_->s_axil_awvalid = 1;
        top_->s_axil_wdata = value;
        top_->s_axil_wstrb = 0xF;
        top_->s_axil_wvalid = 1;
        top_->s_axil_bready = 1;
        bool aw = false, w = false;
        for (int guard = 0; !(aw && w); ++guard) {
            bool awr = top_->s_axil_awready, wr = top_->s_axil_wready;
            tick();
            aw = aw || awr;
            w = w || wr;
            if (aw) top_->s_axil_awvalid = 0;
            if (w) top_->s_axil_wvalid = 0;
            if (guard > 1000) fail("AXI4-Lite write not accepted");
        }
        for (int guard = 0; !top_->s_axil_bvalid; ++guard) {
            tick();
            if (guard > 1000) fail("AXI4-Lite write not answered");
        }
        tick();
        top_->s_axil_bready = 0;
    }

    uint32_t read(uint32_t addr) {
        top_->s_axis_video_tvalid = 0;
        top_->s_axil_araddr = addr;
        top_->s_axil_arvalid = 1;
        top_->s_axil_rready = 1;
        for (int guard = 0; !top_->s_axil_arready; ++guard) {
            tick();
            if (guard > 1000) fail("AXI4-Lite read not accepted");
        }
        tick();
        top_->s_axil_arvalid = 0;
        for (int guard = 0; !top_->s_axil_rvalid; ++guard) {
            tick();
            if (guard > 1000) fail("AXI4-Lite read not answered");
        }
        uint32_t data = top_->s_axil_rdata;
        tick();
        top_->s_axil_rready = 0;
        return data;
    }

    // One clock with beat b offered (or none); returns true when the core took it.
    bool step(const uint8_t* data, const uint8_t* flags) {
        top_->s_axis_video_tvalid = data != nullptr;
        if (data) {
            top_->s_axis_video_tdata = *data;
            top_->s_axis_video_tuser = *flags & 1;
            top_->s_axis_video_tlast = (*flags >> 1) & 1;
        }
        top_->eval();  // tready may depend on the offered beat
        bool taken = data && top_->s_axis_video_tready;
        if (data && !taken) ++stalls_;
        edge();
        return taken;
    }

    uint64_t cycle() const { return cycle_; }
    uint64_t stalls() const { return stalls_; }
    std::vector<std::vector<uint32_t>> records;
    std::vector<uint64_t> record_cycles;

private:
    void idle_inputs() {
        top_->s_axis_video_tvalid = 0;
        top_->s_axil_awvalid = top_->s_axil_wvalid = top_->s_axil_arvalid = 0;
        top_->s_axil_bready = top_->s_axil_rready = 0;
        top_->m_axis_rec_tready = 1;
    }

    // One clock: the falling half settles the inputs set since the last edge, then the rising edge.
    void tick() {
        top_->eval();
        edge();
    }

    // The rising edge, inputs settled; clk stays low afterwards (the next eval is its falling half, which
    // Verilator merges with the settling of the next inputs: two evaluations per clock, not three).
    void edge() {
        // the record sink samples at the rising edge, like the core
        bool take = top_->m_axis_rec_tvalid && top_->m_axis_rec_tready;
        uint32_t word = top_->m_axis_rec_tdata;
        bool last = top_->m_axis_rec_tlast;
        top_->clk = 1;
        top_->eval();
        top_->clk = 0;
        ++cycle_;
        if (take) {
            current_.push_back(word);
            if (last) {
                records.push_back(current_);
                record_cycles.push_back(cycle_);
                current_.clear();
            }
        }
        top_->m_axis_rec_tready = backpressure_ == 0 || (std::rand() % 100) >= backpressure_;
    }

    std::unique_ptr<Vlirs_core> top_;
    int backpressure_;
    uint64_t cycle_ = 0, stalls_ = 0;
    std::vector<uint32_t> current_;
};

// The beats that close frames, as SPEC 3.1 defines them: the FRAME_H-th end of line, or a start of frame
// arriving while a frame is open. A reset abandons the open frame.
class Closes {
public:
    void reset() { open_ = false; frame_h_ = 0; }
    void write(uint32_t addr, uint32_t value) { if (addr == LIRS_REG_FRAME_H) frame_h_ = value & 0xFFFF; }
    bool beat(uint8_t flags) {  // true when this beat closes a frame
        bool closed = false;
        if (flags & 1) {
            closed = open_;
            open_ = true;
            lines_ = 0;
            latched_ = frame_h_;
        }
        if (open_ && (flags & 2) && latched_ && ++lines_ == latched_) {
            open_ = false;
            closed = true;
        }
        return closed;
    }

private:
    bool open_ = false;
    uint32_t frame_h_ = 0, latched_ = 0, lines_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
    Verilated::commandArgs(argc, argv);
    bool check = false;
    int backpressure = 0;
    std::string path;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--check") check = true;
        else if (a == "--backpressure" && i + 1 < argc) backpressure = std::atoi(argv[++i]);
        else if (a == "--seed" && i + 1 < argc) std::srand(std::atoi(argv[++i]));
        else if (a[0] != '+') path = a;
    }
    if (path.empty()) fail("usage: lirs_rtl [--check] [--backpressure PERCENT] [--seed N] CASE.vec");
    // a case for the other REMC build is refused (read_case says so)
    const int params[lirs_vec::N_PARAMS] = {LIRS_MAX_W, LIRS_MAX_H, LIRS_MAX_RUNS, LIRS_N_LINES, LIRS_MAX_PARTS,
                                            LIRS_REMC};
    Case c;
    std::string err = lirs_vec::read_case(path, params, c);
    for (const Event& e : c.events)
        if (err.empty() && !e.reg.empty() && !kRegs.count(e.reg)) err = "no writable register " + e.reg;
    if (!err.empty()) fail(path + ": " + err);
    Bench bench(backpressure);
    Closes closes;
    closes.reset();
    std::vector<uint64_t> close_cycles;
    auto t0 = std::chrono::steady_clock::now();
    // the post-frame stage finishes every closed frame; it is done when STATUS shows it idle twice
    auto drain = [&bench]() {
        for (int idle = 0; idle < 2;) {
            for (int k = 0; k < 64; ++k) bench.step(nullptr, nullptr);
            idle = (bench.read(LIRS_REG_STATUS) & 2) ? 0 : idle + 1;
        }
    };
    size_t ev = 0;
    const uint64_t n = c.beats.size() / 2;
    for (uint64_t i = 0; i < n;) {
        while (ev < c.events.size() && c.events[ev].beat == i) {
            const Event& e = c.events[ev++];
            if (e.reg.empty()) {  // a reset abandons records in flight (SPEC 3.1.1): reset once they are out
                drain();
                bench.reset();
                closes.reset();
            } else {
                bench.write(kRegs.at(e.reg), uint32_t(e.value));
                closes.write(kRegs.at(e.reg), uint32_t(e.value));
            }
        }
        uint64_t at = bench.cycle();
        if (bench.step(&c.beats[2 * i], &c.beats[2 * i + 1])) {
            if (closes.beat(c.beats[2 * i + 1])) close_cycles.push_back(at);
            ++i;
        }
    }
    uint64_t beats_done = bench.cycle();
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    drain();
    // a frame's records follow each other, its last one is part parts - 1 (or the one of parts = 0)
    size_t frame = 0;
    for (size_t k = 0; k < bench.records.size(); ++k) {
        const std::vector<uint32_t>& w = bench.records[k];
        lirs_vec::print_record(k, w);
        if (frame < close_cycles.size())
            std::printf("latency %zu %llu\n", k, (unsigned long long)(bench.record_cycles[k] - close_cycles[frame]));
        const uint32_t part = w[LIRS_FIELD_PART_WORD] >> LIRS_FIELD_PART_LSB & 0xFF;
        const uint32_t parts = w[LIRS_FIELD_PARTS_WORD] >> LIRS_FIELD_PARTS_LSB & 0xFF;
        if (parts == 0 || part + 1 == parts) ++frame;
    }
    const size_t bad = check ? lirs_vec::check_records(path, bench.records, c.expected) : 0;
    std::fprintf(stderr, "%s: %zu records, %llu beats in %llu cycles (%llu input stalls), %.2f Mbeat/s%s\n",
                 path.c_str(), bench.records.size(), (unsigned long long)n, (unsigned long long)beats_done,
                 (unsigned long long)bench.stalls(), n / wall / 1e6, check ? (bad ? ", MISMATCH" : ", all match") : "");
    return bad ? 1 : 0;
}
