// SPDX-License-Identifier: Apache-2.0
// Golden-vector cases for the C++ benches (the HLS runner and the Verilator harness): reading a case and
// naming the record fields in which two records differ. Format: reference/lirs/fixed/vectors.py.
#ifndef LIRS_VECTORS_H
#define LIRS_VECTORS_H

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lirs_layout.h"

namespace lirs_vec {

typedef std::vector<uint32_t> Words;

// The `params` line: MAX_W MAX_H MAX_RUNS N_LINES MAX_PARTS REMC.
constexpr int N_PARAMS = 6;
const char* const MAGIC = "lirs-vectors 3";

struct Field {
    const char* name;
    int word, lsb, width;
};

#define LIRS_VEC_FIELD(NAME) {#NAME, LIRS_FIELD_##NAME##_WORD, LIRS_FIELD_##NAME##_LSB, LIRS_FIELD_##NAME##_WIDTH}
const Field FIELDS[] = {
    LIRS_VEC_FIELD(FLAGS),  LIRS_VEC_FIELD(FRAME_ID), LIRS_VEC_FIELD(WIDTH),     LIRS_VEC_FIELD(HEIGHT),
    LIRS_VEC_FIELD(N_USED), LIRS_VEC_FIELD(N_RUNS),   LIRS_VEC_FIELD(M00),       LIRS_VEC_FIELD(M10),
    LIRS_VEC_FIELD(M01),    LIRS_VEC_FIELD(M20),      LIRS_VEC_FIELD(M11),       LIRS_VEC_FIELD(M02),
    LIRS_VEC_FIELD(M30),    LIRS_VEC_FIELD(M21),      LIRS_VEC_FIELD(M12),       LIRS_VEC_FIELD(M03),
    LIRS_VEC_FIELD(XMIN),   LIRS_VEC_FIELD(XMAX),     LIRS_VEC_FIELD(YMIN),      LIRS_VEC_FIELD(YMAX),
    LIRS_VEC_FIELD(XC),     LIRS_VEC_FIELD(YC),       LIRS_VEC_FIELD(AXIS),      LIRS_VEC_FIELD(DIRECTION),
    LIRS_VEC_FIELD(ROTATION), LIRS_VEC_FIELD(C21),    LIRS_VEC_FIELD(OVERLAP),   LIRS_VEC_FIELD(AREA_SMALL),
    LIRS_VEC_FIELD(AREA_LARGE)};
#undef LIRS_VEC_FIELD

// A register write (reg = its name) or, with an empty name, a reset, before beat `beat`.
struct Event {
    uint64_t beat;
    std::string reg;
    uint64_t value;
};

struct Case {
    std::vector<uint8_t> beats;  // 2 bytes per beat: tdata, then bit 0 tuser, bit 1 tlast
    std::vector<Event> events;
    std::vector<Words> expected;
};

inline uint64_t field_value(const Words& w, const Field& f) {
    uint64_t v = 0;
    for (int k = (f.width + 31) / 32 - 1; k >= 0; k--) v = v << 32 | w[f.word + k];
    v >>= f.lsb;
    return f.width == 64 ? v : v & ((uint64_t(1) << f.width) - 1);
}

// Names of the fields in which two records differ ("unused-bits-of-word-K" for bits outside every field).
inline std::string differences(const Words& got, const Words& want) {
    std::string out;
    Words used(LIRS_RECORD_WORDS, 0);
    for (const Field& f : FIELDS) {
        for (int b = f.lsb; b < f.lsb + f.width; b++) used[f.word + b / 32] |= uint32_t(1) << (b % 32);
        if (field_value(got, f) != field_value(want, f)) {
            out += ' ';
            for (const char* c = f.name; *c; c++) out += char(std::tolower(static_cast<unsigned char>(*c)));
        }
    }
    for (int k = 0; k < LIRS_RECORD_WORDS; k++)
        if ((got[k] ^ want[k]) & ~used[k]) out += " unused-bits-of-word-" + std::to_string(k);
    return out;
}

// Reads a case; `params` are this build's MAX_W, MAX_H, MAX_RUNS, N_LINES, MAX_PARTS, REMC. Returns "" or
// what is wrong.
inline std::string read_case(const std::string& path, const int params[N_PARAMS], Case& c) {
    std::ifstream in(path);
    if (!in) return "cannot read";
    std::string line;
    if (!std::getline(in, line) || line != MAGIC)
        return std::string("not a lirs vector file (the first line must be '") + MAGIC + "')";
    const std::string dir = path.find('/') == std::string::npos ? "" : path.substr(0, path.rfind('/') + 1);
    uint64_t n_beats = 0;
    while (std::getline(in, line)) {
        std::istringstream f(line);
        std::string key;
        if (!(f >> key) || key[0] == '#' || key == "inter") continue;
        if (key == "params") {
            int p[N_PARAMS] = {0, 0, 0, 0, 0, 0};
            for (int k = 0; k < N_PARAMS; k++) f >> p[k];
            if (f.fail()) return "malformed line: " + line;
            if (p[5] != params[5])
                return p[5] ? "a case for a core with REMC = 1, but this build has no REMC"
                            : "a case for a core with REMC = 0, but this build has REMC";
            if (!std::equal(p, p + N_PARAMS, params)) {
                char msg[200];
                std::snprintf(msg, sizeof msg, "params %d %d %d %d %d, but this build has %d %d %d %d %d", p[0],
                              p[1], p[2], p[3], p[4], params[0], params[1], params[2], params[3], params[4]);
                return msg;
            }
        } else if (key == "beats") {
            std::string name;
            f >> name >> n_beats;
            std::ifstream b(dir + name, std::ios::binary);
            c.beats.assign(std::istreambuf_iterator<char>(b), std::istreambuf_iterator<char>());
            if (!b || c.beats.size() != 2 * n_beats) return "cannot read " + name + " or wrong size";
        } else if (key == "write" || key == "reset") {
            Event e = {0, "", 0};
            f >> e.beat;
            if (key == "write") f >> e.reg >> e.value;
            if (f.fail() || e.beat > n_beats || (key == "write" && e.reg.empty())) return "malformed line: " + line;
            c.events.push_back(e);
        } else if (key == "record") {
            unsigned index = 0;
            f >> index;
            Words w;
            std::string hex;
            while (f >> hex) w.push_back(uint32_t(std::stoul(hex, nullptr, 16)));
            if (w.size() != LIRS_RECORD_WORDS || index != c.expected.size())
                return "malformed record " + std::to_string(index);
            c.expected.push_back(w);
        } else {
            return "unknown directive " + key;
        }
    }
    return "";
}

inline void print_record(size_t index, const Words& w) {
    std::printf("record %zu", index);
    for (uint32_t x : w) std::printf(" %08x", x);
    std::printf("\n");
}

// Compares the records with the case's expectations on stderr; returns the number of problems.
inline size_t check_records(const std::string& path, const std::vector<Words>& got, const std::vector<Words>& want) {
    size_t bad = 0;
    for (size_t i = 0; i < got.size() && i < want.size(); i++) {
        const std::string d = differences(got[i], want[i]);
        if (!d.empty()) {
            bad++;
            std::fprintf(stderr, "%s: record %zu differs in:%s\n", path.c_str(), i, d.c_str());
        }
    }
    if (got.size() != want.size()) {
        std::fprintf(stderr, "%s: %zu records, expected %zu\n", path.c_str(), got.size(), want.size());
        bad++;
    }
    std::fprintf(stderr, "%s: %zu records checked, %zu mismatching\n", path.c_str(), want.size(), bad);
    return bad;
}

}  // namespace lirs_vec

#endif
