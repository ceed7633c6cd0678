// SPDX-License-Identifier: Apache-2.0
// part_label (SPEC.md 4.0), the post-frame stage's first step, on the frame's line table: connect joins
// touching runs of adjacent lines (a union-find whose roots are each part's first run), part_stats
// counts each part's pixels and finds its last line and leftmost pixel there, select keeps the first
// MAX_PARTS parts of at least MIN_BLOB pixels in that order, and gather copies each kept part's runs,
// part after part, for the stages after it.
#include "lirs_stages.h"

namespace lirs {
namespace {

// The root of run k, halving the path on the way (every parent is an earlier run).
run_idx_t find(run_idx_t parent[MAX_RUNS], run_idx_t k) {
FIND:
    for (int s = 0; s < MAX_RUNS; s++) {
#pragma HLS LOOP_TRIPCOUNT min = 0 max = 4
        if (parent[k] == k) break;
        parent[k] = parent[parent[k]];
        k = parent[k];
    }
    return k;
}

void join(run_idx_t parent[MAX_RUNS], run_idx_t a, run_idx_t b) {
    const run_idx_t ra = find(parent, a), rb = find(parent, b);
    if (ra < rb) parent[rb] = ra;
    if (rb < ra) parent[ra] = rb;
}

run_idx_t line_start(const run_idx_t rowend[MAX_H], int y) { return y == 0 ? run_idx_t(0) : rowend[y - 1]; }

// connect: run j of line y touches runs i of line y - 1 with xb_i + 1 >= xa_j and xa_i <= xb_j + 1, a range
// of line y - 1 that only moves right from one run of line y to the next
void connect(const Run runs[MAX_RUNS], const run_idx_t rowend[MAX_H], h_t lines, run_idx_t parent[MAX_RUNS]) {
    const run_idx_t n = lines == 0 ? run_idx_t(0) : rowend[lines - 1];
ROOTS:
    for (run_idx_t k = 0; k < n; k++) parent[k] = k;
LINES:
    for (int y = 1; y < int(lines); y++) {
        run_idx_t i = line_start(rowend, y - 1);
        const run_idx_t i_end = rowend[y - 1];
    RUNS:
        for (run_idx_t j = rowend[y - 1]; j < rowend[y]; j++) {
            while (i != i_end && runs[i].xb + 1 < runs[j].xa) i++;    // ends before j: before every later run
        TOUCH:
            for (run_idx_t k = i; k != i_end && runs[k].xa <= runs[j].xb + 1; k++) join(parent, k, j);
        }
    }
}

}  // namespace

void part_label(const Run runs[MAX_RUNS], const run_idx_t rowend[MAX_H], h_t lines, const Frame& f, Parts& parts,
                Run part_runs[MAX_RUNS], y_t part_y[MAX_RUNS]) {
    static run_idx_t parent[MAX_RUNS];  // connect's union-find, then each run's part (its root)
    static n_t area[MAX_RUNS];          // per root: part_stats
    static y_t last_y[MAX_RUNS];
    static x_t last_x[MAX_RUNS];
    static run_idx_t count[MAX_RUNS];
    static part_idx_t slot[MAX_RUNS];   // per root: its kept part, or MAX_PARTS
    connect(runs, rowend, lines, parent);
    // part_stats, in stream order: a root comes before its part's other runs, a line's runs after the last
    const run_idx_t n = lines == 0 ? run_idx_t(0) : rowend[lines - 1];
    int y = 0;
STATS:
    for (run_idx_t k = 0; k < n; k++) {
        while (rowend[y] <= k) y++;
        const run_idx_t r = parent[k] == k ? k : parent[parent[k]];   // parent[k]'s parent is final already
        parent[k] = r;
        const n_t len = runs[k].xb - runs[k].xa + 1;
        if (r == k) {
            area[r] = len;
            count[r] = 1;
            last_y[r] = y;
            last_x[r] = runs[k].xa;
        } else {
            area[r] += len;
            count[r]++;
            if (y != last_y[r]) {
                last_y[r] = y;
                last_x[r] = runs[k].xa;
            }
        }
        slot[k] = MAX_PARTS;
    }
    // select: the roots in order (last line, leftmost pixel), by insertion into the kept list
    run_idx_t kept[MAX_PARTS];
    int n_kept = 0, n_big = 0, n_roots = 0;
    const n_t min_blob = f.regs.min_blob == 0 ? n_t(1) : n_t(f.regs.min_blob);
SELECT:
    for (run_idx_t k = 0; k < n; k++) {
        if (parent[k] != k) continue;
        n_roots++;
        if (area[k] < min_blob) continue;
        n_big++;
        const ap_uint<YW + XW> key = ap_uint<YW + XW>(last_y[k]) << XW | last_x[k];
        int at = n_kept;
        while (at > 0 && (ap_uint<YW + XW>(last_y[kept[at - 1]]) << XW | last_x[kept[at - 1]]) > key) at--;
        if (at == MAX_PARTS) continue;
        for (int s = (n_kept < MAX_PARTS ? n_kept : MAX_PARTS - 1); s > at; s--) kept[s] = kept[s - 1];
        kept[at] = k;
        if (n_kept < MAX_PARTS) n_kept++;
    }
    parts.count = n_kept;
    parts.specks = n_roots - n_big;
    parts.dropped = n_big - n_kept;
    run_idx_t first = 0;
SPANS:
    for (int s = 0; s < n_kept; s++) {
        const run_idx_t r = kept[s];
        slot[r] = s;
        parts.span[s].first = first;
        parts.span[s].count = 0;
        parts.span[s].cut = f.flags[LIRS_FLAG_RUNS_FULL] && last_y[r] + 1 >= f.y_f;
        first += count[r];
    }
    // gather: every run of a kept part to the next place of its part's span
    y = 0;
GATHER:
    for (run_idx_t k = 0; k < n; k++) {
        while (rowend[y] <= k) y++;
        const part_idx_t s = slot[parent[k]];
        if (s == MAX_PARTS) continue;
        const run_idx_t at = parts.span[s].first + parts.span[s].count;
        part_runs[at] = runs[k];
        part_y[at] = y;
        parts.span[s].count++;
    }
}

}  // namespace lirs
