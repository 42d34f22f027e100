// SPDX-License-Identifier: MIT
// The benchmark sets: where each lives under the data folder, its maps and
// their instances, and the results folder.
#include "bench.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <dirent.h>
#include <sys/stat.h>

#include "instances.hpp"

namespace bench {

namespace {

bool dir_exists(const std::string &path) {
    struct stat st;
    return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// Files in `dir` whose names end with `suffix`, sorted.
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

// Width * height from a Moving AI map header, 0 if unreadable: only the
// progress estimate uses it, so a bad map fails later, when loaded.
double header_cells(const std::string &path) {
    FILE *f = std::fopen(path.c_str(), "r");
    if (!f) return 0;
    char line[256], key[16];
    long value = 0;
    double cells = 1;
    int found = 0;
    for (int i = 0; i < 4 && std::fgets(line, sizeof line, f); ++i)
        if (std::sscanf(line, "%15s %ld", key, &value) == 2 &&
            (!std::strcmp(key, "width") || !std::strcmp(key, "height"))) {
            cells *= double(value);
            ++found;
        }
    std::fclose(f);
    return found == 2 ? cells : 0;
}

} // namespace

BenchOptions with_defaults(BenchOptions opts, int instances, int max_maps, int toggles) {
    if (opts.instances == 0) opts.instances = instances;
    if (opts.max_maps == 0) opts.max_maps = max_maps;
    if (opts.toggles == 0) opts.toggles = toggles;
    return opts;
}

bool find_set(const BenchOptions &opts, const std::string &spec, BenchSet &set,
              std::string &error) {
    set = BenchSet{};
    set.scale = opts.scale;
    set.maps_every = opts.maps_every;
    std::string name = spec;
    const size_t slash = name.find('/');
    if (slash != std::string::npos) {
        int32_t m = 0;
        if (!parse_int(name.substr(slash + 1), m) || m < 1) {
            error = "set '" + spec + "': the map stride after / must be a positive integer";
            return false;
        }
        set.maps_every = m;
        name = name.substr(0, slash);
    }
    set.name = name;
    set.base = name;
    const size_t colon = name.find(":x");
    if (colon != std::string::npos) {
        set.base = name.substr(0, colon);
        int32_t k = 0;
        if (!parse_int(name.substr(colon + 2), k) || k < 1 || k > 64) {
            error = "set '" + spec + "': the scale after :x must be 1 to 64";
            return false;
        }
        set.scale = k;
    } else if (set.scale > 1) {
        set.name = name + ":x" + std::to_string(set.scale);
    }
    const std::string &b = set.base;
    if (b == "dao" || b == "bg512" || b == "rooms" || b == "random" || b == "mazes") {
        set.kind = SetKind::MovingAi;
        set.maps_dir = opts.data + "/movingai/" + b + "/maps";
        set.scen_dir = opts.data + "/movingai/" + b + "/scen";
    } else if (b == "adaptive-depth") {
        set.kind = SetKind::Hog;
        set.maps_dir = opts.data + "/rsr2011/" + b + "/maps";
        set.scen_dir = opts.data + "/rsr2011/" + b + "/scen";
    } else if (b == "bgmaps" || b == "rooms256") {
        set.kind = SetKind::Generated;
        set.maps_dir = opts.data + "/rsr2011/" + b + "/maps";
    } else {
        error = "unknown set '" + b + "' (see rsr-bench --help)";
        return false;
    }
    if (!dir_exists(set.maps_dir)) {
        error = "set '" + b + "': no folder " + set.maps_dir;
        return false;
    }
    return true;
}

bool set_jobs(const BenchOptions &opts, const BenchSet &set, std::vector<MapJob> &jobs,
              std::string &error) {
    jobs.clear();
    std::vector<MapJob> all;
    if (set.kind == SetKind::Generated) {
        for (const std::string &m : list_files(set.maps_dir, ".map"))
            all.push_back({m, set.maps_dir + "/" + m, {}});
    } else {
        const std::string suffix = set.kind == SetKind::MovingAi ? ".scen" : ".scenario";
        for (const std::string &f : list_files(set.scen_dir, suffix)) {
            std::vector<MapQueries> rows;
            // HOG scenarios are short (100 rows per map): keep them all.
            const int every = set.kind == SetKind::MovingAi ? opts.every : 1;
            if (!read_scenarios(set.scen_dir + "/" + f, every, rows, error)) return false;
            for (MapQueries &mq : rows)
                all.push_back({mq.map, set.maps_dir + "/" + mq.map, std::move(mq.queries)});
        }
    }
    for (size_t i = 0; i < all.size(); i += size_t(set.maps_every)) {
        if (opts.max_maps > 0 && jobs.size() >= size_t(opts.max_maps)) break;
        all[i].cells = header_cells(all[i].path);
        jobs.push_back(std::move(all[i]));
    }
    if (jobs.empty()) {
        error = "set '" + set.name + "': no maps under " + set.maps_dir;
        return false;
    }
    return true;
}

bool load_cells(const MapJob &job, int scale, Cells &cells, std::string &error) {
    rsr_map *map = nullptr;
    if (rsr_map_load(job.path.c_str(), RSR_NEIGHBORHOOD_8, &map) != RSR_OK) {
        const std::string detail = rsr_last_error();
        // I/O and parse errors usually name the file already.
        error = detail.find(job.path) == std::string::npos ? job.path + ": " + detail : detail;
        return false;
    }
    cells = read_cells(map);
    rsr_map_destroy(map);
    if (scale > 1) cells = scale_cells(cells, scale);
    return true;
}

std::vector<Query> job_queries(const BenchOptions &opts, const BenchSet &set, const MapJob &job,
                               const Cells &cells) {
    if (set.scale == 1 && !job.queries.empty()) {
        const size_t n = job.queries.size(), cap = size_t(opts.max_queries);
        if (cap == 0 || n <= cap) return job.queries;
        std::vector<Query> evenly; // spread over the file's buckets, short to long
        for (size_t i = 0; i < cap; ++i) evenly.push_back(job.queries[i * n / cap]);
        return evenly;
    }
    return random_instances(cells, size_t(opts.instances),
                            instance_seed(opts.seed, set.base + "/" + job.name, set.scale));
}

bool load_sets(const BenchOptions &opts, const std::vector<std::string> &defaults,
               std::vector<BenchSet> &sets, std::vector<std::vector<MapJob>> &jobs,
               std::string &error) {
    for (const std::string &spec : opts.sets.empty() ? defaults : opts.sets) {
        BenchSet s;
        std::vector<MapJob> j;
        if (!find_set(opts, spec, s, error) || !set_jobs(opts, s, j, error)) return false;
        sets.push_back(s);
        jobs.push_back(std::move(j));
    }
    return true;
}

FILE *open_result(const BenchOptions &opts, const std::string &name, std::string &error) {
    if (opts.out.empty()) return nullptr;
    if (mkdir(opts.out.c_str(), 0777) != 0 && errno != EEXIST) {
        error = opts.out + ": " + std::strerror(errno);
        return nullptr;
    }
    const std::string path = opts.out + "/" + name;
    FILE *f = std::fopen(path.c_str(), "w");
    if (!f) error = path + ": " + std::strerror(errno);
    return f;
}

void Progress::report(const std::string &what, bool force) {
    const uint64_t now = now_ns();
    if (!force && now - last_ < 2000000000ULL) return;
    last_ = now;
    const double elapsed = double(now - start_) / 1e9;
    const double frac = total_ > 0 ? done_ / total_ : 1.0;
    const double left = frac > 0.001 ? elapsed * (1.0 - frac) / frac : 0.0;
    std::fprintf(stderr, "[bench %5.1f%%, %4.0fs elapsed, ~%4.0fs left] %s\n", 100.0 * frac,
                 elapsed, left, what.c_str());
}

} // namespace bench
