rsr_sources = files(
  'api.cpp',
  'astar.cpp',
  'batch.cpp',
  'components.cpp',
  'decomposition.cpp',
  'error.cpp',
  'find_path.cpp',
  'map.cpp',
  'open_list.cpp',
  'parse.cpp',
  'path.cpp',
  'rsr_search.cpp',
  'scratch.cpp',
  'slicing.cpp',
  'smooth.cpp',
)
rsr_sym = files('librsr.sym')
rsr_sym_path = meson.current_source_dir() / 'librsr.sym'

cpp = meson.get_compiler('cpp')
rsr_cpp_args = cpp.get_supported_arguments('', '-Wshadow', '-Wconversion-null')

# The internals as a static archive: the shared library takes all of it,
# and white-box tests (tests/test-internal-*.c*) link it directly.
thread_dep = dependency('threads')
rsr_core = static_library('rsr-core', rsr_sources, version_h,
  dependencies : thread_dep,
  include_directories : inc,
  cpp_args : rsr_cpp_args,
  gnu_symbol_visibility : 'hidden',
  pic : true)

librsr = shared_library('rsr',
  link_whole : rsr_core,
  dependencies : thread_dep,
  version : rsr_soversion + '.0.0',
  soversion : rsr_soversion,
  gnu_symbol_visibility : 'hidden',
  link_args : ['-Wl,--version-script,' + rsr_sym_path, '-Wl,--no-undefined'],
  link_depends : rsr_sym,
  install : true)

rsr_dep = declare_dependency(link_with : librsr, include_directories : inc,
                             sources : version_h)
rsr_core_dep = declare_dependency(link_with : rsr_core, include_directories : [inc, include_directories('.')],
                                  sources : version_h)

install_headers('../include/rsr.h')
install_data(version_h, install_dir : get_option('includedir'))

pkg = import('pkgconfig')
pkg.generate(librsr,
  name : 'rsr',
  filebase : 'rsr',
  description : 'Optimal grid pathfinding with Rectangular Symmetry Reduction',
  url : 'https://example.invalid/librsr')
