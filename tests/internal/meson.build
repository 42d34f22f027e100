# White-box tests of lib/ internals: they link the static core directly.
internal_tests = {
  'macro-edges' : 'test-macro-edges.cpp',
  'churn' : 'test-churn.cpp',
  'blocks' : 'test-blocks.cpp',
  'landmarks' : 'test-landmarks.cpp',
  'components' : 'test-components.cpp',
  'maintain' : 'test-maintain.cpp',
}
foreach name, src : internal_tests
  exe = executable('test-internal-' + name, src,
                   include_directories : include_directories('..'),
                   link_with : oracle_lib,
                   dependencies : [rsr_core_dep, check_dep, m_dep])
  test('internal-' + name, exe, timeout : 600, suite : 'unit')
  if name == 'churn'
    # The longest quick test: its two test cases as two meson tests, so
    # that they run in parallel, and first.
    foreach tcase : ['updates', 'fresh']
      test('internal-churn-quick-' + tcase, exe, timeout : 300, suite : quick_suites,
           env : {'RSR_TEST_SCALE' : quick_scale, 'CK_RUN_CASE' : tcase}, priority : 2)
    endforeach
  else
    test('internal-' + name + '-quick', exe, timeout : 300, suite : quick_suites, env : quick_env,
         priority : 1)
  endif
endforeach
