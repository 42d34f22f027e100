# Each example is one self-contained C file using <rsr.h> and libc only: the
# install test builds the same files against the installed library with
# pkg-config, so nothing here may need the build tree.
example_map = meson.project_source_root() / 'data' / 'maps' / 'arena2.map'
foreach name : ['find-path', 'game-loop']
  exe = executable(name, name + '.c', dependencies : rsr_dep, install : false)
  test(name, exe, args : [example_map], suite : ['examples', 'quick'], timeout : 60)
  # Without an argument each example opens data/maps/arena2.map, relative
  # to the source tree, as the README runs them.
  test(name + '-default-map', exe, workdir : meson.project_source_root(),
       suite : ['examples', 'quick'], timeout : 60)
endforeach
