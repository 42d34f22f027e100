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
