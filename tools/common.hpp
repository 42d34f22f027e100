// SPDX-License-Identifier: MIT
// Helpers shared by the rsr subcommands: argument parsing, clocks, grids
// read back through the public API, scenario files and random instances.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include <rsr.h>

namespace tools {

// Exit codes of every subcommand.
constexpr int kExitOk = 0;
constexpr int kExitMismatch = 1; // a wrong or unexpected answer
constexpr int kExitUsage = 2;    // bad arguments, unreadable input, library errors

// Prints "rsr CMD: MESSAGE" (plus rsr_last_error() when it has detail) to
// stderr and returns kExitUsage, so callers can `return fail(...)`.
int fail(const char *cmd, const std::string &message, bool with_library_error = false);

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

// Parses a whole decimal int32; false on junk or overflow.
bool parse_int(const std::string &text, int32_t &out);

inline uint64_t now_ns() {
    return uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::steady_clock::now().time_since_epoch())
                        .count());
}

// The benchmark clock. On a shared machine wall time charges a query for
// every preemption, so by default benchmarks read the thread's CPU time;
// `wall` selects the steady clock. Either way the clock's own cost,
// measured once, is subtracted from each reading.
void use_bench_clock(bool wall);
bool bench_clock_is_wall();
uint64_t bench_now();
// Microseconds from `t0` (a bench_now() value) to now, minus the clock cost.
double bench_us(uint64_t t0);

// A map's cells as plain bytes (row-major, 1 = blocked), read through the
// public API so that the tools depend on include/rsr.h only.
struct Cells {
    int32_t width = 0;
    int32_t height = 0;
    std::vector<uint8_t> blocked;
    uint8_t at(int32_t x, int32_t y) const { return blocked[size_t(y) * size_t(width) + size_t(x)]; }
};

Cells read_cells(const rsr_map *map);
// Every cell becomes a k x k block.
Cells scale_cells(const Cells &in, int32_t k);
// A new map of `cells`; nullptr (with rsr_last_error set) on failure.
rsr_map *make_map(const Cells &cells, rsr_neighborhood nb);

struct Query {
    int32_t sx, sy, gx, gy;
    double optimum; // published optimal cost, or a negative value when unknown
};

// One map's queries from a scenario file.
struct MapQueries {
    std::string map;   // map file name as the scenario names it (folders stripped)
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
// Files in `dir` whose names end with `suffix`, sorted.
std::vector<std::string> list_files(const std::string &dir, const std::string &suffix);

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

// `count` random instances with distinct start and goal in the same
// 4-connected component. On these maps (no corner cutting) 8-connected
// reachability equals 4-connected reachability, so every instance is
// solvable in both neighbourhoods, as the paper required. Fewer than `count`
// only when the map has no component of two or more cells.
std::vector<Query> random_instances(const Cells &cells, size_t count, uint64_t seed);

double median(std::vector<double> values);
double percentile(std::vector<double> values, double p);
double mean(const std::vector<double> &values);

} // namespace tools
