// SPDX-License-Identifier: Apache-2.0
// lirs_hls [--check] CASE.vec: replays a golden-vector case (format: reference/lirs/fixed/vectors.py)
// through lirs_core, with every register write and reset at its beat, and prints each record as
// "record I W0 ... W35". With --check it compares every record field with the case's expected records;
// exit status 1 on a mismatch, 2 on an unreadable case.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "lirs_core.h"
#include "lirs_vectors.h"

namespace {

using lirs_vec::Case;
using lirs_vec::Event;
using lirs_vec::Words;

// The rw registers, in the order of lirs_core's arguments; the REMC registers only in REMC builds.
enum {
    CTRL, THRESHOLD, FRAME_H, ALPHA, ITER_LIMIT, EQ_THR, CS_THR, ISO_THR, MIN_AREA, REF_ANGLE, MIN_BLOB,
#if LIRS_REMC
    REMC_A11, REMC_A12, REMC_A13, REMC_A21, REMC_A22, REMC_A23, REMC_A31, REMC_A32,
#endif
    N_REGS
};

struct Reg {
    const char* name;
    uint32_t reset;
};

#define REG(NAME) {#NAME, LIRS_REG_##NAME##_RESET}
const Reg REGS[N_REGS] = {REG(CTRL),    REG(THRESHOLD), REG(FRAME_H),  REG(ALPHA),     REG(ITER_LIMIT), REG(EQ_THR),
                          REG(CS_THR),  REG(ISO_THR),   REG(MIN_AREA), REG(REF_ANGLE), REG(MIN_BLOB),
#if LIRS_REMC
                          REG(REMC_A11), REG(REMC_A12), REG(REMC_A13), REG(REMC_A21), REG(REMC_A22),
                          REG(REMC_A23), REG(REMC_A31), REG(REMC_A32),
#endif
};

// The registers of the REMC option (layout.toml): in a build without it their offsets are unmapped, and
// a write to them is ignored, as in the model.
const char* const OPTIONAL_REGS[] = {"REMC_A11", "REMC_A12", "REMC_A13", "REMC_A21",
                                     "REMC_A22", "REMC_A23", "REMC_A31", "REMC_A32"};
constexpr int IGNORED = -2;

// The register's index, IGNORED for an option's register this build lacks, -1 for no writable register.
int reg_index(const std::string& name) {
    for (int r = 0; r < N_REGS; r++)
        if (name == REGS[r].name) return r;
    for (const char* opt : OPTIONAL_REGS)
        if (name == opt) return IGNORED;
    return -1;
}

// The host side of the core: the register file, the beat source and the record sink.
class Host {
  public:
    explicit Host(const Case& c) : c_(c) { reset_regs(); }

    // Feed beats up to (not including) beat `to`; soft_reset first resets the core.
    bool run(uint64_t to, bool soft_reset) {
        for (; pos_ < to; pos_++) {
            video_beat b;
            b.data = c_.beats[2 * pos_];
            b.user = c_.beats[2 * pos_ + 1] & 1;
            b.last = c_.beats[2 * pos_ + 1] >> 1 & 1;
            b.keep = b.strb = 1;
            b.id = b.dest = 0;
            video_.write(b);
        }
        ap_uint<32> id, config, capacity, frames, dropped;
        ap_uint<LIRS_REG_STATUS_WIDTH> status;
        lirs_core(video_, result_, regs_[CTRL], regs_[THRESHOLD], regs_[FRAME_H], regs_[ALPHA], regs_[ITER_LIMIT],
                  regs_[EQ_THR], regs_[CS_THR], regs_[ISO_THR], regs_[MIN_AREA], regs_[REF_ANGLE], regs_[MIN_BLOB],
#if LIRS_REMC
                  regs_[REMC_A11], regs_[REMC_A12], regs_[REMC_A13], regs_[REMC_A21], regs_[REMC_A22],
                  regs_[REMC_A23], regs_[REMC_A31], regs_[REMC_A32],
#endif
                  ap_uint<32>(video_.size()), soft_reset, id, config, capacity, frames, dropped, status);
        if (soft_reset) since_reset_ = 0;
        while (!result_.empty()) {
            const result_word o = result_.read();
            word_.push_back(uint32_t(o.data));
            if (bool(o.last) != (word_.size() == LIRS_RECORD_WORDS)) return false;
            if (o.last) {
                records.push_back(word_);
                word_.clear();
                since_reset_++;
            }
        }
        return word_.empty() && video_.empty() && frames == since_reset_ && id == LIRS_REG_ID_RESET &&
               capacity == (uint32_t(lirs::MAX_PARTS) | uint32_t(lirs::REMC) << 8 | uint32_t(lirs::MAX_RUNS) << 16);
    }

    void write(int reg, uint64_t value) {
        if (reg != IGNORED) regs_[reg] = uint32_t(value);
    }

    void reset_regs() {
        for (int r = 0; r < N_REGS; r++) regs_[r] = REGS[r].reset;
    }

    uint64_t pos() const { return pos_; }

    std::vector<Words> records;

  private:
    const Case& c_;
    uint32_t regs_[N_REGS];
    uint64_t pos_ = 0;
    uint32_t since_reset_ = 0;
    Words word_;
    hls::stream<video_beat> video_;
    hls::stream<result_word> result_;
};

}  // namespace

int main(int argc, char** argv) {
    const bool check = argc == 3 && std::strcmp(argv[1], "--check") == 0;
    if (argc != 2 + check) {
        std::fprintf(stderr, "usage: lirs_hls [--check] CASE.vec\n");
        return 2;
    }
    const std::string path = argv[argc - 1];
    const int params[lirs_vec::N_PARAMS] = {lirs::MAX_W,   lirs::MAX_H,     lirs::MAX_RUNS,
                                            lirs::N_LINES, lirs::MAX_PARTS, lirs::REMC};
    Case c;
    std::string err = lirs_vec::read_case(path, params, c);
    for (const Event& e : c.events)
        if (err.empty() && !e.reg.empty() && reg_index(e.reg) == -1) err = "no writable register " + e.reg;
    if (!err.empty()) {
        std::fprintf(stderr, "lirs_hls: %s: %s\n", path.c_str(), err.c_str());
        return 2;
    }
    Host host(c);
    bool ok = true;
    for (const Event& e : c.events) {
        if (e.beat > host.pos()) ok &= host.run(e.beat, false);
        if (!e.reg.empty()) {
            host.write(reg_index(e.reg), e.value);
        } else {
            host.reset_regs();
            ok &= host.run(host.pos(), true);
        }
    }
    ok &= host.run(c.beats.size() / 2, false);
    if (!ok)
        std::fprintf(stderr, "%s: the record stream or the FRAMES/ID/CAPACITY registers are malformed\n", path.c_str());
    for (size_t i = 0; i < host.records.size(); i++) lirs_vec::print_record(i, host.records[i]);
    if (!check) return ok ? 0 : 1;
    return ok && lirs_vec::check_records(path, host.records, c.expected) == 0 ? 0 : 1;
}
