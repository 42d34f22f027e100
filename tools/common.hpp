// SPDX-License-Identifier: MIT
// Helpers shared by the rsr subcommands and by the benchmark program
// (bench/): exit codes, argument parsing, a clock, grids read back through
// the public API, scenario files and medians.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include <rsr.h>

namespace tools {

// Exit codes of every rsr subcommand and of rsr-bench.
constexpr int kExitOk = 0;
constexpr int kExitMismatch = 1; // a wrong or unexpected answer
constexpr int kExitUsage = 2;    // bad arguments, unreadable input, library errors

// Prints "PROGRAM: MESSAGE" (plus rsr_last_error() when it has detail) to
// stderr and returns kExitUsage, so callers can `return fail(...)`.
// PROGRAM names what failed as the user typed it: "rsr path", "rsr-bench".
int fail(const char *program, const std::string &message, bool with_library_error = false);

// A command line split into flags (--name, --name VALUE) and positionals.
class Args {
public:
    // `valued` lists the flags that take a value ("--maps"); any other
    // argument starting with "--" is a boolean flag.
    Args(int argc, char **argv, std::vector<std::string> valued);
    bool has(const std::string &flag) const;
    // The flag's value, or `fallback` when the flag is absent.
    std::string get(const std::string &flag, const std::string &fallback) const;
    // As get, parsed as a non-negative integer; sets `ok` false on junk.
    long get_long(const std::string &flag, long fallback, bool &ok) const;
    const std::vector<std::string> &positional() const { return positional_; }
    // The first flag not in `known`, or "" when every flag is known.
    std::string unknown(const std::vector<std::string> &known) const;

private:
    std::vector<std::string> valued_;
    std::vector<std::pair<std::string, std::string>> flags_;
    std::vector<std::string> positional_;
};

// The search flags of rsr path and rsr scen: --astar, --jps, --jps-plus, --jps-pruned or
// --wavefront
// (at most one; RSR without any). False, with `error` set, for two at once.
bool algorithm_flag(const Args &args, rsr_algorithm &out, std::string &error);
// What the commands print for an algorithm.
const char *algorithm_label(rsr_algorithm algorithm);
// Whether the algorithm needs rsr_preprocess.
inline bool needs_preprocess(rsr_algorithm a) {
    return a == RSR_ALGORITHM_RSR || a == RSR_ALGORITHM_JPS_PLUS || a == RSR_ALGORITHM_JPS_PRUNED ||
           a == RSR_ALGORITHM_JPS_LANDMARKS;
}

// Parses a whole decimal int32; false on junk or overflow.
bool parse_int(const std::string &text, int32_t &out);

inline uint64_t now_ns() {
    return uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::steady_clock::now().time_since_epoch())
                        .count());
}

// A map's cells as plain bytes (row-major, 1 = blocked), read through the
// public API so that the tools depend on include/rsr.h only.
struct Cells {
    int32_t width = 0;
    int32_t height = 0;
    std::vector<uint8_t> blocked;
    uint8_t at(int32_t x, int32_t y) const {
        return blocked[size_t(y) * size_t(width) + size_t(x)];
    }
};

Cells read_cells(const rsr_map *map);

struct Query {
    int32_t sx, sy, gx, gy;
    double optimum; // published optimal cost, or a negative value when unknown
};

// One map's queries from a scenario file.
struct MapQueries {
    std::string map; // map file name as the scenario names it (folders stripped)
    std::vector<Query> queries;
};

// Reads a Moving AI .scen file ("version 1", then bucket map w h sx sy gx gy
// length) or a HOG .scenario file ("3", then map sx sy gx gy length; its
// lengths allow corner cutting, so they are dropped). Rows are grouped by map
// in order of first appearance; `every` keeps rows 0, every, 2*every, ...
// counted over the whole file. Returns false with `error` set on failure.
bool read_scenarios(const std::string &path, int every, std::vector<MapQueries> &out,
                    std::string &error);

// The map a scenario names: `maps_dir`/NAME when maps_dir is given, else
// ../maps/NAME beside the scenario, else NAME in the scenario's folder.
std::string resolve_map(const std::string &scen_path, const std::string &map_name,
                        const std::string &maps_dir);

std::string base_name(const std::string &path);
std::string dir_name(const std::string &path);
bool file_exists(const std::string &path);

// The p-th percentile (0 to 100) of `values`, interpolated; 0 when empty.
double percentile(std::vector<double> values, double p);
double median(std::vector<double> values);

} // namespace tools
