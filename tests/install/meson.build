# Install and consume (suite 'install'): `meson install` into a scratch
# DESTDIR, then programs are built against that tree the ways users do:
# pkg-config (the examples and consumer.c), CMake's find_package, and a
# fully static link. Each needs the whole build, hence the depends.
install_tests = {
  'install-consume' : ['run.sh', [meson.project_version()]],
  'install-cmake' : ['cmake.sh', []],
  'install-static' : ['static.sh', []],
}
foreach name, script : install_tests
  test(name, find_program('bash'),
    args : [files(script[0]), meson.project_source_root(), meson.project_build_root()] + script[1],
    depends : [librsr, librsr_static],
    suite : 'install', timeout : 300, is_parallel : false)
endforeach
