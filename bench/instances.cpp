// SPDX-License-Identifier: MIT
#include "instances.hpp"

namespace bench {

Cells scale_cells(const Cells &in, int32_t k) {
    Cells out;
    out.width = in.width * k;
    out.height = in.height * k;
    out.blocked.resize(size_t(out.width) * size_t(out.height));
    for (int32_t y = 0; y < out.height; ++y)
        for (int32_t x = 0; x < out.width; ++x)
            out.blocked[size_t(y) * size_t(out.width) + size_t(x)] = in.at(x / k, y / k);
    return out;
}

rsr_map *make_map(const Cells &cells, rsr_neighborhood nb) {
    rsr_map *map = nullptr;
    if (rsr_map_create(cells.width, cells.height, cells.blocked.data(), nb, &map) != RSR_OK)
        return nullptr;
    return map;
}

uint64_t Rng::next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

uint64_t hash_string(const std::string &s) {
    uint64_t h = 1469598103934665603ULL; // FNV-1a
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
    return h;
}

uint64_t instance_seed(uint64_t seed, const std::string &key, int scale) {
    return seed ^ hash_string(key) ^ (uint64_t(scale) * 0x9e3779b97f4a7c15ULL);
}

namespace {

// 4-connected component id per cell (-1 for blocked) and each component's size.
void label_components(const Cells &c, std::vector<int32_t> &label, std::vector<size_t> &size) {
    label.assign(c.blocked.size(), -1);
    size.clear();
    std::vector<size_t> stack;
    for (size_t start = 0; start < c.blocked.size(); ++start) {
        if (c.blocked[start] || label[start] >= 0) continue;
        const int32_t id = int32_t(size.size());
        size.push_back(0);
        label[start] = id;
        stack.push_back(start);
        while (!stack.empty()) {
            const size_t i = stack.back();
            stack.pop_back();
            ++size.back();
            const int32_t x = int32_t(i % size_t(c.width)), y = int32_t(i / size_t(c.width));
            const int32_t nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
            for (int k = 0; k < 4; ++k) {
                if (nx[k] < 0 || ny[k] < 0 || nx[k] >= c.width || ny[k] >= c.height) continue;
                const size_t j = size_t(ny[k]) * size_t(c.width) + size_t(nx[k]);
                if (c.blocked[j] || label[j] >= 0) continue;
                label[j] = id;
                stack.push_back(j);
            }
        }
    }
}

} // namespace

std::vector<Query> random_instances(const Cells &cells, size_t count, uint64_t seed) {
    std::vector<int32_t> label;
    std::vector<size_t> size;
    label_components(cells, label, size);
    std::vector<size_t> usable; // free cells whose component has a second cell
    for (size_t i = 0; i < label.size(); ++i)
        if (label[i] >= 0 && size[size_t(label[i])] >= 2) usable.push_back(i);
    std::vector<Query> out;
    if (usable.empty()) return out;
    Rng rng(seed);
    const size_t w = size_t(cells.width);
    while (out.size() < count) {
        // Rejection sampling: uniform over connected ordered pairs, which is
        // what "random solvable instance" means. Bounded so that a map of many
        // tiny components cannot stall; the paper's maps never hit the bound.
        size_t s = usable[rng.below(usable.size())], g = s;
        for (int tries = 0; tries < 10000 && (g == s || label[g] != label[s]); ++tries)
            g = usable[rng.below(usable.size())];
        if (g == s || label[g] != label[s]) continue;
        out.push_back({int32_t(s % w), int32_t(s / w), int32_t(g % w), int32_t(g / w), -1.0});
    }
    return out;
}

} // namespace bench
