# The library's code, in layers, lowest first (lib/LAYERS is the list that
# tests/layers/check-layers.py reads); a file includes only its own layer
# and those below, by folder ("search/scratch.hpp", lib/ the include
# root), and no includes close a cycle:
#   base/        basic structures, the grid and its bits, errors, parsing
#   structures/  what preprocessing builds on the grid: rectangles, run
#                ends, the block tree, landmarks, components
#   search/      the searches, their scratch and the table of them
#   map/         the map, its agent views, updates, maintenance, and the
#                probes that choose its default search
#   query/       one-shot, sliced, batch and nearest-goal queries
#   api/         the C entry points of include/rsr.h
rsr_sources = files(
  'base/bitgrid.cpp',
  'base/error.cpp',
  'base/huge_pages.cpp',
  'base/open_list.cpp',
  'base/parse.cpp',
  'structures/blocks.cpp',
  'structures/components.cpp',
  'structures/decomposition.cpp',
  'structures/landmarks.cpp',
  'structures/run_ends.cpp',
  'search/astar.cpp',
  'search/jps_counted.cpp',
  'search/jps_search.cpp',
  'search/path.cpp',
  'search/rsr_search.cpp',
  'search/scratch.cpp',
  'search/searches.cpp',
  'search/smooth.cpp',
  'search/wavefront.cpp',
  'map/agents.cpp',
  'map/map.cpp',
  'map/probes.cpp',
  'query/batch.cpp',
  'query/find_path.cpp',
  'query/nearest.cpp',
  'query/slicing.cpp',
  'api/api.cpp',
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
  include_directories : [inc, include_directories('.')],
  cpp_args : rsr_cpp_args,
  gnu_symbol_visibility : 'hidden',
  pic : true)

# The shared library is the product with the stable ABI (tests/abi): always
# built, since the bindings and the ABI tests load it; installed unless the
# build asks for static libraries only.
rsr_static_only = get_option('default_library') == 'static'
librsr = shared_library('rsr',
  link_whole : rsr_core,
  dependencies : thread_dep,
  version : rsr_soversion + '.0.0',
  soversion : rsr_soversion,
  gnu_symbol_visibility : 'hidden',
  link_args : ['-Wl,--version-script,' + rsr_sym_path, '-Wl,--no-undefined'],
  link_depends : rsr_sym,
  build_by_default : not rsr_static_only,
  install : not rsr_static_only,
  install_dir : rsr_wheel ? rsr_wheel_dir : get_option('libdir'))

# librsr.a (-Ddefault_library=both or static): one prelinked object whose
# only global definitions are the rsr_* names, like the shared library's
# exports (lib/static-archive.sh says how).
rsr_cxx_runtime = ['-lstdc++', '-lm'] # what the C++ inside needs from a C link
librsr_static = []
if get_option('default_library') != 'shared' and not rsr_wheel
  librsr_static = custom_target('rsr-static',
    input : [rsr_sym, rsr_core],
    output : 'librsr.a',
    command : [find_program('bash'), files('static-archive.sh'), '@INPUT0@', '@INPUT1@', '@OUTPUT@',
               find_program('ld'), find_program('objcopy'), find_program('ar'), find_program('nm')],
    depend_files : files('static-archive.sh'),
    install : true,
    install_dir : get_option('libdir'),
    install_tag : 'devel')
endif

rsr_core_dep = declare_dependency(link_with : rsr_core, include_directories : [inc, include_directories('.')],
                                  sources : version_h)
if rsr_static_only
  rsr_dep = declare_dependency(link_with : librsr_static, include_directories : inc,
                               dependencies : thread_dep, link_args : rsr_cxx_runtime,
                               sources : version_h)
else
  rsr_dep = declare_dependency(link_with : librsr, include_directories : inc,
                               sources : version_h)
endif
# A parent project's dependency('rsr') finds this one when librsr is its
# subproject (README, "Use from a meson project").
meson.override_dependency('rsr', rsr_dep)

# What a development install adds: the header, pkg-config and CMake files.
# A wheel (pyproject.toml) carries only the shared library and the binding.
if not rsr_wheel
  install_headers('../include/rsr.h')
  install_data(version_h, install_dir : get_option('includedir'))

  pkg = import('pkgconfig')
  pkg.generate(
    name : 'rsr',
    filebase : 'rsr',
    description : 'Optimal grid pathfinding with Rectangular Symmetry Reduction',
    libraries : '-L${libdir} -lrsr',
    libraries_private : [thread_dep] + rsr_cxx_runtime)

  # Relative to lib/cmake/rsr where the prefix allows it, so the installed
  # tree can move; absolute otherwise.
  libdir = get_option('libdir')
  incdir = get_option('includedir')
  if libdir.startswith('/')
    cmake_prefix = get_option('prefix')
  else
    cmake_prefix = '${CMAKE_CURRENT_LIST_DIR}'
    foreach part : (libdir / 'cmake' / 'rsr').split('/')
      cmake_prefix += '/..'
    endforeach
  endif
  libdir_expr = libdir.startswith('/') ? libdir : '${_rsr_prefix}/' + libdir
  cmake_conf = configuration_data()
  cmake_conf.set('CMAKE_PREFIX_EXPR', cmake_prefix)
  cmake_conf.set('INCDIR_EXPR', incdir.startswith('/') ? incdir : '${_rsr_prefix}/' + incdir)
  cmake_conf.set('SHARED_FILE', rsr_static_only ? '' : libdir_expr / 'librsr.so.' + rsr_soversion + '.0.0')
  cmake_conf.set('SONAME', 'librsr.so.' + rsr_soversion)
  cmake_conf.set('STATIC_FILE', get_option('default_library') == 'shared' ? '' : libdir_expr / 'librsr.a')
  cmake_conf.set('CXX_RUNTIME', 'stdc++;m')
  cmake_conf.set('VERSION', meson.project_version())
  cmake_conf.set('MAJOR', meson.project_version().split('.')[0])
  cmake_conf.set('SIZEOF_VOID_P', cpp.sizeof('void*'))
  cmake_dir = libdir / 'cmake' / 'rsr'
  configure_file(input : 'cmake/rsrConfig.cmake.in', output : 'rsrConfig.cmake',
                 configuration : cmake_conf, install_dir : cmake_dir, install_tag : 'devel')
  configure_file(input : 'cmake/rsrConfigVersion.cmake.in', output : 'rsrConfigVersion.cmake',
                 configuration : cmake_conf, install_dir : cmake_dir, install_tag : 'devel')
endif
