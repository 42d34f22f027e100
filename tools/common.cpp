// SPDX-License-Identifier: MIT
#include "common.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace tools {

int fail(const char *program, const std::string &message, bool with_library_error) {
    const char *detail = with_library_error ? rsr_last_error() : "";
    if (detail[0]) std::fprintf(stderr, "%s: %s: %s\n", program, message.c_str(), detail);
    else std::fprintf(stderr, "%s: %s\n", program, message.c_str());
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

double percentile(std::vector<double> values, double p) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    // Nearest rank on the sorted sample, interpolating between neighbours.
    const double pos = p / 100.0 * double(values.size() - 1);
    const size_t lo = size_t(pos);
    const size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (values[hi] - values[lo]) * (pos - double(lo));
}

double median(std::vector<double> values) { return percentile(std::move(values), 50.0); }

bool algorithm_flag(const Args &args, rsr_algorithm &out, std::string &error) {
    const struct {
        const char *flag;
        rsr_algorithm algorithm;
    } flags[] = {
        {"--astar", RSR_ALGORITHM_ASTAR},         {"--jps", RSR_ALGORITHM_JPS},
        {"--jps-plus", RSR_ALGORITHM_JPS_PLUS},   {"--jps-pruned", RSR_ALGORITHM_JPS_PRUNED},
        {"--wavefront", RSR_ALGORITHM_WAVEFRONT}, {"--landmarks", RSR_ALGORITHM_JPS_LANDMARKS}};
    const char *seen = nullptr;
    out = RSR_ALGORITHM_RSR;
    for (const auto &f : flags) {
        if (!args.has(f.flag)) continue;
        if (seen) {
            error = std::string(seen) + " and " + f.flag + " exclude each other";
            return false;
        }
        seen = f.flag;
        out = f.algorithm;
    }
    return true;
}

const char *algorithm_label(rsr_algorithm algorithm) {
    switch (algorithm) {
    case RSR_ALGORITHM_ASTAR: return "A*";
    case RSR_ALGORITHM_JPS: return "JPS";
    case RSR_ALGORITHM_JPS_PLUS: return "JPS+";
    case RSR_ALGORITHM_JPS_PRUNED: return "JPS pruned";
    case RSR_ALGORITHM_WAVEFRONT: return "wavefront";
    case RSR_ALGORITHM_JPS_LANDMARKS: return "JPS with landmarks";
    default: return "RSR";
    }
}

} // namespace tools
