# rsr, the installed command-line program. It uses the public API only:
# include/rsr.h and the shared library (rsr_dep), never lib/ internals.

# The helpers rsr shares with the benchmark program (bench/rsr-bench):
# argument parsing, exit codes, scenario files, medians.
cli_common = static_library('rsr-cli-common', 'common.cpp', dependencies : rsr_dep)
cli_common_dep = declare_dependency(link_with : cli_common, dependencies : rsr_dep,
                                    include_directories : include_directories('.'))

rsr_tool_sources = files(
  'cmd_path.cpp',
  'cmd_scen.cpp',
  'main.cpp',
  'render.cpp',
)

# rsr render writes PNG through libpng when it is there, SVG always.
png_dep = dependency('libpng', required : get_option('png'))

rsr_tool = executable('rsr', rsr_tool_sources,
  dependencies : [cli_common_dep, png_dep],
  cpp_args : ['-DRSR_HAVE_PNG=' + (png_dep.found() ? '1' : '0')],
  install : true)

# The shipped sample scenarios (data/) must all be answered optimally, by
# RSR in both neighbourhoods and by A*; bad usage must fail.
sample_scen = files('../data/scen/16room_000.map.scen', '../data/scen/arena2.map.scen',
                    '../data/scen/den101d.map.scen')
test('rsr-scen-samples-8', rsr_tool, args : ['scen', sample_scen], suite : ['tools', 'quick'])
test('rsr-scen-samples-4', rsr_tool, args : ['scen', '--4', sample_scen], suite : ['tools', 'quick'])
test('rsr-scen-samples-astar', rsr_tool, args : ['scen', '--astar', sample_scen],
     suite : ['tools', 'quick'])
test('rsr-scen-samples-jps', rsr_tool, args : ['scen', '--jps', sample_scen], suite : ['tools', 'quick'])
test('rsr-scen-samples-jps-4', rsr_tool, args : ['scen', '--jps', '--4', sample_scen],
     suite : ['tools', 'quick'])
test('rsr-scen-samples-jps-plus', rsr_tool, args : ['scen', '--jps-plus', sample_scen],
     suite : ['tools', 'quick'])
test('rsr-scen-samples-jps-plus-4', rsr_tool,
     args : ['scen', '--jps-plus', '--4', sample_scen], suite : ['tools', 'quick'])
test('rsr-scen-samples-jps-pruned', rsr_tool, args : ['scen', '--jps-pruned', sample_scen],
     suite : ['tools', 'quick'])
test('rsr-scen-samples-jps-pruned-4', rsr_tool,
     args : ['scen', '--jps-pruned', '--4', sample_scen], suite : ['tools', 'quick'])
test('rsr-usage-error', rsr_tool, args : ['path', 'no-such.map'], should_fail : true,
     suite : ['tools', 'quick'])
test('rsr-path-repeat', rsr_tool,
     args : ['path', files('../data/maps/arena2.map'), '91', '2', '279', '207', '--repeat', '3'],
     suite : ['tools', 'quick'])
# A blocked goal: --nearest answers with the path to the reachable cell
# nearest to it (exit 0), where plain rsr path fails.
test('rsr-path-nearest', rsr_tool,
     args : ['path', files('../data/maps/arena2.map'), '91', '2', '0', '0', '--nearest'],
     suite : ['tools', 'quick'])
