// SPDX-License-Identifier: MIT
#include "common.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <numeric>
#include <sstream>
#include <sys/stat.h>
#include <time.h>

namespace tools {

int fail(const char *cmd, const std::string &message, bool with_library_error) {
    const char *detail = with_library_error ? rsr_last_error() : "";
    if (detail[0])
        std::fprintf(stderr, "rsr %s: %s: %s\n", cmd, message.c_str(), detail);
    else
        std::fprintf(stderr, "rsr %s: %s\n", cmd, message.c_str());
    return kExitUsage;
}

Args::Args(int argc, char **argv, std::vector<std::string> valued) : valued_(std::move(valued)) {
    for (int i = 0; i < argc; ++i) {
        std::string a = argv[i];
        if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
            std::string value;
            const size_t eq = a.find('=');
            if (eq != std::string::npos) {
                value = a.substr(eq + 1);
                a = a.substr(0, eq);
            } else if (std::find(valued_.begin(), valued_.end(), a) != valued_.end() &&
                       i + 1 < argc) {
                value = argv[++i];
            }
            flags_.emplace_back(a, value);
        } else {
            positional_.push_back(a);
        }
    }
}

bool Args::has(const std::string &flag) const {
    for (const auto &f : flags_)
        if (f.first == flag) return true;
    return false;
}

std::string Args::get(const std::string &flag, const std::string &fallback) const {
    // The last occurrence wins, as in most command-line programs.
    std::string value = fallback;
    for (const auto &f : flags_)
        if (f.first == flag) value = f.second;
    return value;
}

long Args::get_long(const std::string &flag, long fallback, bool &ok) const {
    if (!has(flag)) return fallback;
    const std::string v = get(flag, "");
    char *end = nullptr;
    errno = 0;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end || errno || n < 0) {
        ok = false;
        return fallback;
    }
    return n;
}

std::string Args::unknown(const std::vector<std::string> &known) const {
    for (const auto &f : flags_)
        if (std::find(known.begin(), known.end(), f.first) == known.end()) return f.first;
    return "";
}

bool parse_int(const std::string &text, int32_t &out) {
    char *end = nullptr;
    errno = 0;
    const long n = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end || errno || n < INT32_MIN || n > INT32_MAX) return false;
    out = int32_t(n);
    return true;
}

namespace {

bool g_wall = false;
double g_overhead_us = 0.0;

uint64_t read_clock() {
    if (g_wall) return now_ns();
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return uint64_t(ts.tv_sec) * 1000000000ULL + uint64_t(ts.tv_nsec);
}

} // namespace

void use_bench_clock(bool wall) {
    g_wall = wall;
    g_overhead_us = 0.0;
    std::vector<double> empty(201);
    for (double &e : empty) {
        const uint64_t t0 = read_clock();
        e = double(read_clock() - t0) / 1e3;
    }
    g_overhead_us = median(empty);
}

bool bench_clock_is_wall() { return g_wall; }

uint64_t bench_now() { return read_clock(); }

double bench_us(uint64_t t0) {
    const double us = double(read_clock() - t0) / 1e3 - g_overhead_us;
    return us > 0.0 ? us : 0.0;
}

Cells read_cells(const rsr_map *map) {
    Cells c;
    c.width = rsr_map_width(map);
    c.height = rsr_map_height(map);
    c.blocked.resize(size_t(c.width) * size_t(c.height));
    for (int32_t y = 0; y < c.height; ++y)
        for (int32_t x = 0; x < c.width; ++x)
            c.blocked[size_t(y) * size_t(c.width) + size_t(x)] =
                uint8_t(rsr_map_is_blocked(map, x, y));
    return c;
}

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

namespace {

std::vector<std::string> split_fields(const std::string &line) {
    std::vector<std::string> f;
    std::istringstream in(line);
    for (std::string w; in >> w;) f.push_back(w);
    return f;
}

bool to_double(const std::string &s, double &out) {
    char *end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return !s.empty() && !*end;
}

} // namespace

bool read_scenarios(const std::string &path, int every, std::vector<MapQueries> &out,
                    std::string &error) {
    std::ifstream in(path);
    if (!in) {
        error = path + ": " + std::strerror(errno);
        return false;
    }
    std::string line;
    if (!std::getline(in, line)) {
        error = path + ": empty file";
        return false;
    }
    const std::vector<std::string> head = split_fields(line);
    const bool movingai = head.size() == 2 && head[0] == "version";
    const bool hog = head.size() == 1 && head[0] == "3";
    if (!movingai && !hog) {
        error = path + ": line 1: neither \"version 1\" (Moving AI) nor \"3\" (HOG)";
        return false;
    }
    long row = -1, lineno = 1;
    while (std::getline(in, line)) {
        ++lineno;
        const std::vector<std::string> f = split_fields(line);
        if (f.empty()) continue;
        ++row;
        if (every > 1 && row % every != 0) continue;
        const size_t need = movingai ? 9 : 6;
        const size_t first = movingai ? 4 : 1;
        Query q{};
        int32_t *coords[4] = {&q.sx, &q.sy, &q.gx, &q.gy};
        bool ok = f.size() >= need;
        for (int i = 0; ok && i < 4; ++i) ok = parse_int(f[first + size_t(i)], *coords[i]);
        double length = -1.0;
        if (ok && movingai) ok = to_double(f[8], length);
        if (!ok) {
            error = path + ": line " + std::to_string(lineno) + ": malformed scenario row";
            return false;
        }
        q.optimum = movingai ? length : -1.0;
        const std::string map = base_name(f[movingai ? 1 : 0]);
        if (out.empty() || out.back().map != map) {
            auto it = std::find_if(out.begin(), out.end(),
                                   [&](const MapQueries &m) { return m.map == map; });
            if (it == out.end()) {
                out.push_back({map, {}});
            } else {
                // Rare: a map reappears after another; keep its rows together.
                MapQueries moved = std::move(*it);
                out.erase(it);
                out.push_back(std::move(moved));
            }
        }
        out.back().queries.push_back(q);
    }
    return true;
}

std::string base_name(const std::string &path) {
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string dir_name(const std::string &path) {
    const size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

bool file_exists(const std::string &path) {
    struct stat st;
    return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string resolve_map(const std::string &scen_path, const std::string &map_name,
                        const std::string &maps_dir) {
    if (!maps_dir.empty()) return maps_dir + "/" + map_name;
    const std::string dir = dir_name(scen_path);
    const std::string beside = dir + "/../maps/" + map_name;
    if (file_exists(beside)) return beside;
    return dir + "/" + map_name;
}

std::vector<std::string> list_files(const std::string &dir, const std::string &suffix) {
    std::vector<std::string> names;
    DIR *d = opendir(dir.c_str());
    if (!d) return names;
    while (const dirent *e = readdir(d)) {
        const std::string n = e->d_name;
        if (n.size() > suffix.size() &&
            n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
            names.push_back(n);
    }
    closedir(d);
    std::sort(names.begin(), names.end());
    return names;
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

double median(std::vector<double> values) { return percentile(std::move(values), 50.0); }

double percentile(std::vector<double> values, double p) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    // Nearest rank on the sorted sample, interpolating between neighbours.
    const double pos = p / 100.0 * double(values.size() - 1);
    const size_t lo = size_t(pos);
    const size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (values[hi] - values[lo]) * (pos - double(lo));
}

double mean(const std::vector<double> &values) {
    if (values.empty()) return 0.0;
    return std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
}

} // namespace tools
