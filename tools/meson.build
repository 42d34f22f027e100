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
  'textbook_astar.cpp',
)

rsr_tool = executable('rsr', rsr_tool_sources,
  dependencies : rsr_dep,
  cpp_args : ['-DRSR_DEFAULT_DATA="' + shared_data + '"'],
  install : true)
