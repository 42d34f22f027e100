# Robustness tests: concurrency, allocation failure, limits.
robust_inc = include_directories('..')
robust_oracle = files('../oracle.c')

# Many threads on one map. It links the static internals (the same code as
# librsr.so) so that the clang ThreadSanitizer build in
# .ci/steps/40-sanitizers.sh can build just this program: clang cannot link
# librsr.so with a sanitizer (lib/ passes -Wl,--no-undefined and clang's
# runtimes are static), and its shared TSan runtime crashes at start-up.
test_threads = executable('test-threads', 'test-threads.c', robust_oracle,
  include_directories : robust_inc,
  dependencies : [rsr_core_dep, check_dep, m_dep, dependency('threads')])
test('threads', test_threads,
  args : [meson.project_source_root() / 'data' / 'maps' / 'arena2.map'],
  suite : ['robust', 'unit'],
  timeout : 600)
test('threads-quick', test_threads,
  args : [meson.project_source_root() / 'data' / 'maps' / 'arena2.map'],
  suite : quick_suites, env : quick_env, timeout : 300, priority : 1)

# Allocation failure on the Nth operator new, and size limits. The test
# replaces the global operator new; linked with the static internals (as
# test-threads is) so the replacement and the library code are one program.
test_alloc = executable('test-alloc', 'test-alloc.cpp', robust_oracle,
  include_directories : robust_inc,
  dependencies : [rsr_core_dep, check_dep, m_dep, dependency('threads')])
test('alloc', test_alloc, suite : ['robust', 'unit'], timeout : 600)
test('alloc-quick', test_alloc, suite : quick_suites, env : quick_env, timeout : 300, priority : 1)

# The ABI against tests/abi/baseline.abi (tests/abi/README.md), registered
# here because tests/abi/meson.build belongs to the other ABI tests.
if find_program('abidiff', required : false).found() and find_program('abidw', required : false).found()
  test('abi-baseline', find_program('../abi/abi-check.sh'),
    args : [librsr],
    suite : ['abi', 'quick'],
    timeout : 120)
endif
