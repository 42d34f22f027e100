# Consumers that build librsr themselves (suite 'consumers'): a meson
# project vendoring it as a subproject, pip installing the source tree, and
# the C# binding under Mono. Each skips (exit 77) with a message when its
# tools are missing; scripts/install-deps.sh installs them all.
bash = find_program('bash')
test('consumer-subproject', bash,
  args : [files('subproject.sh'), meson.project_source_root()],
  suite : 'consumers', timeout : 300, is_parallel : false)
test('consumer-pip', bash,
  args : [files('pip.sh'), meson.project_source_root(), meson.project_build_root()],
  suite : 'consumers', timeout : 300, is_parallel : false)
