oracle_lib = static_library('oracle', 'oracle.c', include_directories : inc,
                            dependencies : rsr_dep)
m_dep = meson.get_compiler('c').find_library('m', required : false)
test_deps = [rsr_dep, check_dep, m_dep]

# One program per API area.
test_programs = {
  'oracle' : 'test-oracle.c',
}
foreach name, src : test_programs
  exe = executable('test-' + name, src, link_with : oracle_lib, dependencies : test_deps)
  test(name, exe, timeout : 900, suite : 'unit')
endforeach

subdir('internal')
subdir('robust')
