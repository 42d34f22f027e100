# White-box tests of lib/ internals: they link the static core directly.
internal_tests = {
  'macro-edges' : 'test-macro-edges.cpp',
  'churn' : 'test-churn.cpp',
  'blocks' : 'test-blocks.cpp',
  'landmarks' : 'test-landmarks.cpp',
  'maintain' : 'test-maintain.cpp',
}
foreach name, src : internal_tests
  exe = executable('test-internal-' + name, src,
                   include_directories : include_directories('..'),
                   link_with : oracle_lib,
                   dependencies : [rsr_core_dep, check_dep, m_dep])
  test('internal-' + name, exe, timeout : 600, suite : 'unit')
endforeach
