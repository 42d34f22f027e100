# Install and consume (suite 'install'): `meson install` into a scratch
# DESTDIR, then the examples and consumer.c are built against that tree
# through pkg-config and run. Needs the whole build, hence the depends.
test('install-consume', find_program('bash'),
  args : [files('run.sh'), meson.project_source_root(), meson.project_build_root(),
          meson.project_version()],
  depends : [librsr],
  suite : 'install', timeout : 300, is_parallel : false)
