# The C in README.md works as written (suite 'readme'): every ```c block
# compiles against the built library and runs (run.sh).
test('readme-c', find_program('bash'),
  args : [files('run.sh'), meson.project_source_root(), meson.project_build_root()] +
         meson.get_compiler('c').cmd_array(),
  depends : [librsr],
  suite : ['readme', 'quick'], timeout : 120)
