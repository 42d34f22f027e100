# rsr-bench, the benchmark program: built, not installed. Like rsr it uses
# the public API only (include/rsr.h and the shared library), plus the
# helpers it shares with rsr (tools/common.hpp). It finds the benchmark
# data at run time (rsr-bench --help).
rsr_bench = executable('rsr-bench',
  'rsr_bench.cpp',
  'instances.cpp',
  'measure.cpp',
  'paper.cpp',
  'scaling.cpp',
  'sets.cpp',
  'textbook_astar.cpp',
  'threads.cpp',
  'updates.cpp',
  dependencies : cli_common_dep,
  install : false)

# The stand-alone programs, each one C file named after it
# (rsr-bench-NAME from rsr_bench_NAME.c; bench/README.md says what each
# measures). Public API only, not installed. A query with no path, and a
# time-sliced query against a one-shot one:
executable('rsr-bench-nopath', 'rsr_bench_nopath.c', dependencies : rsr_dep, install : false)
executable('rsr-bench-sliced', 'rsr_bench_sliced.c', dependencies : rsr_dep, install : false)
# A nearest-goal query against a plain one (blocked, cut-off and reachable goals).
executable('rsr-bench-nearest', 'rsr_bench_nearest.c', dependencies : rsr_dep, install : false)
# A large map with and without RSR_OPTION_RECTANGLES: build, memory,
# updates and queries (not in CI's quick mode, but for a tiny run).
executable('rsr-bench-large', 'rsr_bench_large.c',
  dependencies : [rsr_dep, meson.get_compiler('c').find_library('m', required : false)],
  install : false)
# Two builds of the library on the same queries in one process: what a
# change did, without the noise between two programs. Loads the builds with
# dlopen: no link to librsr.
executable('rsr-bench-compare-builds', 'rsr_bench_compare_builds.c',
  dependencies : [meson.get_compiler('c').find_library('dl', required : false),
                  meson.get_compiler('c').find_library('m', required : false)],
  install : false)
# The same for rsr_update_cell: two builds, one scaled map each, the same
# toggles in turn.
executable('rsr-bench-compare-updates', 'rsr_bench_compare_updates.c',
  dependencies : [meson.get_compiler('c').find_library('dl', required : false),
                  meson.get_compiler('c').find_library('m', required : false)],
  install : false)
# The probes' cost model (lib/map/probes.cpp): times and counts the
# candidates for the default on Moving AI maps and fits the weights of
# kProbeCandidate (bench/rsr_bench_calibrate_probes.cpp). Links the internals.
executable('rsr-bench-calibrate-probes', 'rsr_bench_calibrate_probes.cpp',
  dependencies : rsr_core_dep,
  install : false)

# rsr_map_maintain once a frame after churn, two builds in one process
# (bench/rsr_bench_compare_maintain.c): the longest call, the frames to done, and the
# queries during the backlog against a fresh preprocess.
executable('rsr-bench-compare-maintain', 'rsr_bench_compare_maintain.c',
  dependencies : [meson.get_compiler('c').find_library('dl', required : false),
                  meson.get_compiler('c').find_library('m', required : false)],
  install : false)
