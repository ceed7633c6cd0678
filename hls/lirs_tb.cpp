// lirs_hls [--check] CASE.vec: replays a golden-vector case (format: reference/lirs/fixed/vectors.py)
// through lirs_core, with every register write and reset at its beat, and prints each record as
// "record I W0 ... W33". With --check it compares every record field with the case's expected records;
// exit status 1 on a mismatch, 2 on an unreadable case.
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lirs_core.h"

namespace {

typedef std::vector<uint32_t> Words;

// The rw registers, in the order of lirs_core's arguments.
enum { CTRL, THRESHOLD, FRAME_H, ALPHA, ITER_LIMIT, EQ_THR, CS_THR, ISO_THR, MIN_AREA, REF_ANGLE, N_REGS };

struct Reg {
    const char* name;
    uint32_t reset;
};

#define REG(NAME) {#NAME, LIRS_REG_##NAME##_RESET}
const Reg REGS[N_REGS] = {REG(CTRL),   REG(THRESHOLD), REG(FRAME_H), REG(ALPHA),    REG(ITER_LIMIT),
                          REG(EQ_THR), REG(CS_THR),    REG(ISO_THR), REG(MIN_AREA), REG(REF_ANGLE)};

struct Field {
    const char* name;
    int word, lsb, width;
};

#define FIELD(NAME) {#NAME, LIRS_FIELD_##NAME##_WORD, LIRS_FIELD_##NAME##_LSB, LIRS_FIELD_##NAME##_WIDTH}
const Field FIELDS[] = {FIELD(FLAGS),     FIELD(FRAME_ID),  FIELD(WIDTH),      FIELD(HEIGHT),    FIELD(N_USED),
                        FIELD(N_RUNS),    FIELD(M00),       FIELD(M10),        FIELD(M01),       FIELD(M20),
                        FIELD(M11),       FIELD(M02),       FIELD(M30),        FIELD(M21),       FIELD(M12),
                        FIELD(M03),       FIELD(XMIN),      FIELD(XMAX),       FIELD(YMIN),      FIELD(YMAX),
                        FIELD(XC),        FIELD(YC),        FIELD(AXIS),       FIELD(DIRECTION), FIELD(ROTATION),
                        FIELD(C21),       FIELD(OVERLAP),   FIELD(AREA_SMALL), FIELD(AREA_LARGE)};

struct Event {
    uint64_t beat;
    int reg;  // -1: reset
    uint64_t value;
};

struct Case {
    std::vector<uint8_t> beats;  // 2 bytes per beat: tdata, then bit 0 tuser, bit 1 tlast
    std::vector<Event> events;
    std::vector<Words> expected;
};

uint64_t field_value(const Words& w, const Field& f) {
    uint64_t v = 0;
    for (int k = (f.width + 31) / 32 - 1; k >= 0; k--) v = v << 32 | w[f.word + k];
    v >>= f.lsb;
    return f.width == 64 ? v : v & ((uint64_t(1) << f.width) - 1);
}

std::string lower(const char* s) {
    std::string out(s);
    for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// Names of the fields in which two records differ ("unused bits" for bits outside every field).
std::string differences(const Words& got, const Words& want) {
    std::string out;
    Words used(LIRS_RECORD_WORDS, 0);
    for (const Field& f : FIELDS) {
        for (int b = f.lsb; b < f.lsb + f.width; b++) used[f.word + b / 32] |= uint32_t(1) << (b % 32);
        if (field_value(got, f) != field_value(want, f)) out += " " + lower(f.name);
    }
    for (int k = 0; k < LIRS_RECORD_WORDS; k++)
        if ((got[k] ^ want[k]) & ~used[k]) out += " unused-bits-of-word-" + std::to_string(k);
    return out;
}

bool fail(const std::string& path, const std::string& why) {
    std::fprintf(stderr, "lirs_hls: %s: %s\n", path.c_str(), why.c_str());
    return false;
}

bool read_case(const std::string& path, Case& c) {
    std::ifstream in(path);
    if (!in) return fail(path, "cannot read");
    std::string line;
    if (!std::getline(in, line) || line != "lirs-vectors 1") return fail(path, "not a lirs vector file");
    const std::string dir = path.find('/') == std::string::npos ? "" : path.substr(0, path.rfind('/') + 1);
    uint64_t n_beats = 0;
    while (std::getline(in, line)) {
        std::istringstream f(line);
        std::string key;
        if (!(f >> key) || key[0] == '#' || key == "inter") continue;
        if (key == "params") {
            int p[4] = {0, 0, 0, 0};
            f >> p[0] >> p[1] >> p[2] >> p[3];
            if (p[0] != lirs::MAX_W || p[1] != lirs::MAX_H || p[2] != lirs::MAX_RUNS || p[3] != lirs::N_LINES) {
                char msg[160];
                std::snprintf(msg, sizeof msg, "params %d %d %d %d, but this build has %d %d %d %d", p[0], p[1],
                              p[2], p[3], lirs::MAX_W, lirs::MAX_H, lirs::MAX_RUNS, lirs::N_LINES);
                return fail(path, msg);
            }
        } else if (key == "beats") {
            std::string name;
            f >> name >> n_beats;
            std::ifstream b(dir + name, std::ios::binary);
            c.beats.assign(std::istreambuf_iterator<char>(b), std::istreambuf_iterator<char>());
            if (!b || c.beats.size() != 2 * n_beats) return fail(path, "cannot read " + name + " or wrong size");
        } else if (key == "write" || key == "reset") {
            Event e = {0, -1, 0};
            std::string reg;
            f >> e.beat;
            if (key == "write") {
                f >> reg >> e.value;
                for (int r = 0; r < N_REGS; r++)
                    if (reg == REGS[r].name) e.reg = r;
                if (e.reg < 0) return fail(path, "no writable register " + reg);
            }
            if (f.fail() || e.beat > n_beats) return fail(path, "malformed line: " + line);
            c.events.push_back(e);
        } else if (key == "record") {
            unsigned index = 0;
            f >> index;
            Words w;
            std::string hex;
            while (f >> hex) w.push_back(uint32_t(std::stoul(hex, nullptr, 16)));
            if (w.size() != LIRS_RECORD_WORDS || index != c.expected.size())
                return fail(path, "malformed record " + std::to_string(index));
            c.expected.push_back(w);
        } else {
            return fail(path, "unknown directive " + key);
        }
    }
    return true;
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
        ap_uint<32> id, config, frames, dropped;
        ap_uint<LIRS_REG_STATUS_WIDTH> status;
        lirs_core(video_, result_, regs_[CTRL], regs_[THRESHOLD], regs_[FRAME_H], regs_[ALPHA], regs_[ITER_LIMIT],
                  regs_[EQ_THR], regs_[CS_THR], regs_[ISO_THR], regs_[MIN_AREA], regs_[REF_ANGLE],
                  ap_uint<32>(video_.size()), soft_reset, id, config, frames, dropped, status);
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
        return word_.empty() && video_.empty() && frames == since_reset_ && id == LIRS_REG_ID_RESET;
    }

    void write(int reg, uint64_t value) { regs_[reg] = uint32_t(value); }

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
    Case c;
    if (!read_case(path, c)) return 2;
    Host host(c);
    bool ok = true;
    for (const Event& e : c.events) {
        if (e.beat > host.pos()) ok &= host.run(e.beat, false);
        if (e.reg >= 0) {
            host.write(e.reg, e.value);
        } else {
            host.reset_regs();
            ok &= host.run(host.pos(), true);
        }
    }
    ok &= host.run(c.beats.size() / 2, false);
    if (!ok) std::fprintf(stderr, "%s: the record stream or the FRAMES/ID registers are malformed\n", path.c_str());
    for (size_t i = 0; i < host.records.size(); i++) {
        std::printf("record %zu", i);
        for (uint32_t w : host.records[i]) std::printf(" %08x", w);
        std::printf("\n");
    }
    if (!check) return ok ? 0 : 1;
    size_t bad = 0;
    for (size_t i = 0; i < host.records.size() && i < c.expected.size(); i++) {
        const std::string d = differences(host.records[i], c.expected[i]);
        if (!d.empty()) {
            bad++;
            std::fprintf(stderr, "%s: record %zu differs in:%s\n", path.c_str(), i, d.c_str());
        }
    }
    if (host.records.size() != c.expected.size()) {
        std::fprintf(stderr, "%s: %zu records, expected %zu\n", path.c_str(), host.records.size(), c.expected.size());
        ok = false;
    }
    std::fprintf(stderr, "%s: %zu records checked, %zu mismatching\n", path.c_str(), c.expected.size(), bad);
    return ok && bad == 0 ? 0 : 1;
}
