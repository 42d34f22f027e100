# rsr-bench, the benchmark program: built, not installed. Like rsr it uses
# the public API only (include/rsr.h and the shared library), plus the
# helpers it shares with rsr (tools/common.hpp). It finds the benchmark
# data at run time (rsr-bench --help).
rsr_bench = executable('rsr-bench',
  'instances.cpp',
  'main.cpp',
  'measure.cpp',
  'paper.cpp',
  'scaling.cpp',
  'sets.cpp',
  'textbook_astar.cpp',
  'threads.cpp',
  'updates.cpp',
  dependencies : cli_common_dep,
  install : false)

# Issue-14 micro-benchmarks (public API only, not installed): the cost of a
# no-path query, and of a time-sliced query against a one-shot one.
executable('bench-nopath', 'bench_nopath.c', dependencies : rsr_dep, install : false)
executable('bench-sliced', 'bench_sliced.c', dependencies : rsr_dep, install : false)
# A nearest-goal query against a plain one (blocked, cut-off and reachable goals).
executable('bench-nearest', 'bench_nearest.c', dependencies : rsr_dep, install : false)
# A large map with and without RSR_OPTION_RECTANGLES: build, memory,
# updates and queries (issue 13's table; not in CI's quick mode).
executable('bench-large', 'bench_large.c',
  dependencies : [rsr_dep, meson.get_compiler('c').find_library('m', required : false)],
  install : false)
# Two builds of the library on the same queries in one process
# (bench/compare_builds.c: what a change did, without the noise between
# two programs). Loads the builds with dlopen: no link to librsr.
executable('rsr-compare-builds', 'compare_builds.c',
  dependencies : [meson.get_compiler('c').find_library('dl', required : false),
                  meson.get_compiler('c').find_library('m', required : false)],
  install : false)
# The same for rsr_update_cell (bench/compare_updates.c): two builds, one
# scaled map each, the same toggles in turn.
executable('rsr-compare-updates', 'compare_updates.c',
  dependencies : [meson.get_compiler('c').find_library('dl', required : false),
                  meson.get_compiler('c').find_library('m', required : false)],
  install : false)
# rsr_map_maintain once a frame after churn, two builds in one process
# (bench/compare_maintain.c): the longest call, the frames to done, and the
# queries during the backlog against a fresh preprocess.
executable('rsr-compare-maintain', 'compare_maintain.c',
  dependencies : [meson.get_compiler('c').find_library('dl', required : false),
                  meson.get_compiler('c').find_library('m', required : false)],
  install : false)
