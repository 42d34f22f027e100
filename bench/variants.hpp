// SPDX-License-Identifier: MIT
// The algorithms rsr-bench times: one row per variant. The paper's
// comparison (paper.cpp) times every row on the same instances, --scaling
// the rows marked `in_scaling`; their tables, CSV columns and checks follow
// this list. A new search is one row here (its rsr_algorithm value, on the
// preprocessed map with both options on). --updates and --threads measure
// RSR's own machinery (its repair, rsr_find_paths choosing by the map) and
// keep A* against RSR.
#pragma once

#include <cstddef>
#include <string>

#include <rsr.h>

namespace bench {

struct Variant {
    const char *key;         // CSV name: the variant column, the t_KEY and e_KEY stems
    const char *label;       // table label; "ERR" reads 4ERR or 8ERR by neighbourhood
    bool textbook;           // the independent textbook A* instead of librsr
    rsr_algorithm algorithm; // what rsr_find_path_with runs (librsr rows)
    bool pr, op;             // the map's RSR options; both on is the preprocessed map itself
    bool in_scaling;         // also timed by --scaling and --threads
};

constexpr Variant kVariants[] = {
    {"textbook", "textbook A*", true, RSR_ALGORITHM_ASTAR, true, true, false},
    {"astar", "librsr A*", false, RSR_ALGORITHM_ASTAR, true, true, true},
    {"err", "ERR", false, RSR_ALGORITHM_RSR, false, false, false},
    {"err_pr", "ERR+PR", false, RSR_ALGORITHM_RSR, true, false, false},
    {"err_op", "ERR+OP", false, RSR_ALGORITHM_RSR, false, true, false},
    {"rsr", "RSR", false, RSR_ALGORITHM_RSR, true, true, true},
    {"jps", "JPS", false, RSR_ALGORITHM_JPS, true, true, true},
    {"jps_plus", "JPS+", false, RSR_ALGORITHM_JPS_PLUS, true, true, true},
    {"jps_pruned", "JPS pruned", false, RSR_ALGORITHM_JPS_PRUNED, true, true, true},
    {"landmarks", "JPS landmarks", false, RSR_ALGORITHM_JPS_LANDMARKS, true, true, true},
    // 4-connected only: on 8-connected maps it answers as JPS.
    {"wavefront", "wavefront", false, RSR_ALGORITHM_WAVEFRONT, true, true, true},
    // What rsr_find_path runs on the preprocessed map (RSR_ALGORITHM_AUTO).
    {"default", "default", false, RSR_ALGORITHM_AUTO, true, true, true},
};
constexpr size_t kNumVariants = sizeof kVariants / sizeof kVariants[0];

constexpr size_t variant_index(const char *key) {
    for (size_t v = 0; v < kNumVariants; ++v) {
        const char *a = kVariants[v].key, *b = key;
        while (*a && *a == *b) ++a, ++b;
        if (*a == *b) return v;
    }
    return kNumVariants;
}

// The baseline every speedup divides by, and the variant whose speedup
// --scaling reports.
constexpr size_t kBaseline = variant_index("astar");
constexpr size_t kRsr = variant_index("rsr");
static_assert(kBaseline < kNumVariants && kRsr < kNumVariants, "kVariants lost a row");

// Whether the variant runs on the preprocessed map itself (no copy with
// other options).
constexpr bool on_base_map(const Variant &v) { return v.pr && v.op; }

inline std::string variant_label(size_t v, bool eight) {
    const std::string l = kVariants[v].label;
    if (eight && kVariants[v].algorithm == RSR_ALGORITHM_WAVEFRONT) return l + "=JPS";
    return l.compare(0, 3, "ERR") == 0 ? (eight ? "8" : "4") + l : l;
}

} // namespace bench
