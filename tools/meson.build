# rsr, the command-line program. It uses the public API only: include/rsr.h
# and the shared library (rsr_dep), never lib/ internals.
shared_data = get_option('shared_data')
if shared_data == ''
  shared_data = meson.project_source_root() / '..' / 'shared' / 'data'
endif

rsr_tool_sources = files(
  'bench.cpp',
  'bench_extra.cpp',
  'bench_paper.cpp',
  'cmd_path.cpp',
  'cmd_scen.cpp',
  'common.cpp',
  'main.cpp',
  'render.cpp',
  'textbook_astar.cpp',
)

# rsr render writes PNG through libpng when it is there, SVG always.
png_dep = dependency('libpng', required : get_option('png'))

rsr_tool = executable('rsr', rsr_tool_sources,
  dependencies : [rsr_dep, png_dep],
  cpp_args : ['-DRSR_DEFAULT_DATA="' + shared_data + '"',
              '-DRSR_HAVE_PNG=' + (png_dep.found() ? '1' : '0')],
  install : true)

# The shipped sample scenarios (data/) must all be answered optimally, by
# RSR in both neighbourhoods and by A*; bad usage must fail.
sample_scen = files('../data/scen/16room_000.map.scen', '../data/scen/arena2.map.scen',
                    '../data/scen/den101d.map.scen')
test('rsr-scen-samples-8', rsr_tool, args : ['scen', sample_scen], suite : 'tools')
test('rsr-scen-samples-4', rsr_tool, args : ['scen', '--4', sample_scen], suite : 'tools')
test('rsr-scen-samples-astar', rsr_tool, args : ['scen', '--astar', sample_scen],
     suite : 'tools')
test('rsr-usage-error', rsr_tool, args : ['path', 'no-such.map'], should_fail : true,
     suite : 'tools')

# Issue-14 micro-benchmarks (public API only, not installed): the cost of a
# no-path query, and of a time-sliced query against a one-shot one.
executable('bench-nopath', 'bench_nopath.c', dependencies : rsr_dep, install : false)
executable('bench-sliced', 'bench_sliced.c', dependencies : rsr_dep, install : false)
