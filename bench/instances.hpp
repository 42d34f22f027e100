// SPDX-License-Identifier: MIT
// The grids and instances the benchmarks run on: scaled copies of a map,
// maps made from cells, and reproducible random instances.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common.hpp"

namespace bench {

using namespace tools;

// Every cell becomes a k x k block.
Cells scale_cells(const Cells &in, int32_t k);
// A new map of `cells`; nullptr (with rsr_last_error set) on failure.
rsr_map *make_map(const Cells &cells, rsr_neighborhood nb);

// splitmix64: a tiny seeded generator whose output is the same everywhere
// (std::uniform_int_distribution is not), so instance sets are reproducible.
class Rng {
public:
    explicit Rng(uint64_t seed) : state_(seed) {}
    uint64_t next();
    // Uniform in [0, n).
    uint64_t below(uint64_t n) { return next() % n; }

private:
    uint64_t state_;
};

uint64_t hash_string(const std::string &s);

// The seed of the instances generated for `key` (a map's name) at `scale`:
// the same run after run, different from map to map and scale to scale.
uint64_t instance_seed(uint64_t seed, const std::string &key, int scale);

// `count` random instances with distinct start and goal in the same
// 4-connected component. On these maps (no corner cutting) 8-connected
// reachability equals 4-connected reachability, so every instance is
// solvable in both neighbourhoods, as the paper required. Fewer than `count`
// only when the map has no component of two or more cells.
std::vector<Query> random_instances(const Cells &cells, size_t count, uint64_t seed);

} // namespace bench
