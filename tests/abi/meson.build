# ABI checks (suite 'abi'): exports == version script == header, the
# soname, and the public header under strict C and C++ with gcc and clang.
bash = find_program('bash')
abi_header = meson.project_source_root() / 'include' / 'rsr.h'
abi_incdir = meson.project_source_root() / 'include'
abi_builddir = meson.project_build_root()

test('abi-exports', bash,
  args : [files('check-exports.sh'), librsr, rsr_sym, abi_header, abi_builddir],
  depends : librsr, suite : ['abi', 'quick'])
test('abi-soname', bash, args : [files('check-soname.sh'), librsr],
  depends : librsr, suite : ['abi', 'quick'])
foreach compiler : [['gcc', 'c'], ['clang', 'c'], ['g++', 'c++'], ['clang++', 'c++']]
  test('abi-header-' + compiler[0], bash,
    args : [files('check-header.sh'), compiler[0], compiler[1], abi_incdir, abi_builddir],
    suite : ['abi', 'quick'])
endforeach
