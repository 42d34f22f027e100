# What the test programs share: the independent reference (oracle.h) and
# the set-up helpers (helpers.h).
oracle_lib = static_library('test-support', 'oracle.c', 'helpers.c', include_directories : inc,
                            dependencies : [rsr_dep, check_dep])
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

# The quick tier, `meson test --suite quick` (scripts/test.sh --quick):
# every unit program once more, as NAME-quick, with the randomised work
# cut to RSR_TEST_SCALE=0.05, beside the fast suites (abi, readme, tools,
# examples, fuzz replay), which carry 'quick' too. The copies are also in
# suite 'quick-scaled', which the default setup below leaves out of plain
# `meson test`: the full suite runs every test once, at full scale.
quick_scale = '0.05'
quick_env = environment()
quick_env.set('RSR_SHARED_DATA', shared_data)
quick_env.set('RSR_SOURCE_ROOT', meson.project_source_root())
quick_env.set('RSR_TEST_SCALE', quick_scale)
quick_suites = ['quick', 'quick-scaled']
add_test_setup('full', is_default : true, exclude_suites : ['quick-scaled'])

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
  'dynamic' : 'test-dynamic.c',
  'request' : 'test-request.c',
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
  test(name + '-quick', exe, timeout : 300, suite : quick_suites, env : quick_env, priority : 1)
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
    exclude_suites : ['abi', 'install', 'consumers', 'bindings', 'doc', 'layers', 'quick-scaled'],
    timeout_multiplier : 10)
endif

subdir('abi')
subdir('install')
subdir('consumers')
subdir('internal')
subdir('robust')
subdir('readme')
subdir('layers')
