oracle_lib = static_library('oracle', 'oracle.c', include_directories : inc,
                            dependencies : rsr_dep)
m_dep = meson.get_compiler('c').find_library('m', required : false)
test_deps = [rsr_dep, check_dep, m_dep, dependency('threads')]

# The Moving AI benchmark data; tests that need it skip (exit 77) without it.
shared_data = get_option('shared_data')
if shared_data == ''
  shared_data = meson.project_source_root() / '..' / 'shared' / 'data'
endif
test_env = environment()
test_env.set('RSR_SHARED_DATA', shared_data)
test_env.set('RSR_SOURCE_ROOT', meson.project_source_root())

# One program per API area.
test_programs = {
  'oracle' : 'test-oracle.c',
  'core' : 'test-core.c',
  'map' : 'test-map.c',
  'path' : 'test-path.c',
  'options' : 'test-options.c',
  'update' : 'test-update.c',
  'batch' : 'test-batch.c',
  'agents' : 'test-agents.c',
  'movingai' : 'test-movingai.c',
  'jps' : 'test-jps.c',
  'components' : 'test-components.c',
  'smooth' : 'test-smooth.c',
  'sliced' : 'test-sliced.c',
  'nearest' : 'test-nearest.c',
  'sliced-sized' : 'test-sliced-sized.c',
  'dynamic' : 'test-dynamic.c',
  'determinism' : 'test-determinism.c',
}
foreach name, src : test_programs
  exe = executable('test-' + name, src, link_with : oracle_lib, dependencies : test_deps)
  if name == 'movingai'
    # Two meson tests from one program, so that they run in parallel: the
    # sampled cases, and every row of rooms and bg512 ("full sets").
    test(name, exe, timeout : 900, suite : 'unit', env : test_env)
    full_env = environment()
    full_env.set('RSR_SHARED_DATA', shared_data)
    full_env.set('RSR_SOURCE_ROOT', meson.project_source_root())
    full_env.set('RSR_MOVINGAI_FULL', '1')
    test('movingai-full', exe, timeout : 900, suite : 'unit', env : full_env)
  else
    test(name, exe, timeout : 900, suite : 'unit', env : test_env)
  endif
endforeach

# `meson test --setup valgrind`: every compiled test under memcheck, Check
# not forking (so valgrind sees the tests themselves) and the random work
# cut. Suites driven by bash, Python or LuaJIT are left out: memcheck would
# check the interpreter, not librsr.
valgrind = find_program('valgrind', required : false)
if valgrind.found()
  add_test_setup('valgrind',
    exe_wrapper : [valgrind, '--error-exitcode=1', '--leak-check=full',
                   '--show-leak-kinds=definite,indirect,possible',
                   '--errors-for-leak-kinds=definite,indirect,possible',
                   '--track-origins=yes', '--quiet'],
    env : ['CK_FORK=no', 'RSR_TEST_SCALE=0.02'],
    exclude_suites : ['abi', 'install', 'consumers', 'bindings', 'doc', 'layers'],
    timeout_multiplier : 10)
endif

subdir('abi')
subdir('install')
subdir('consumers')
subdir('internal')
subdir('robust')
subdir('readme')
subdir('layers')
