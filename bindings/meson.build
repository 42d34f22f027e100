# Bindings, tested with the real interpreters against the library just built.
# A missing interpreter (or pytest) skips its test with a message instead of
# failing the build: a distribution builder may have neither.

binding_env = environment()
binding_env.set('RSR_LIBRARY', librsr.full_path())
binding_env.set('RSR_MAPS_DIR', meson.project_source_root() / 'data' / 'maps')
binding_env.set('RSR_HEADER', meson.project_source_root() / 'include' / 'rsr.h')

# Debian's interpreter first: pytest and NumPy come from Debian packages,
# and a python3 earlier on PATH (pyenv) may lack them.
py = find_program('/usr/bin/python3', 'python3', required : false)
if py.found() and run_command(py, '-c', 'import pytest', check : false).returncode() == 0
  test('python', py,
       args : ['-m', 'pytest', '-q', '-p', 'no:cacheprovider',
               meson.current_source_dir() / 'python' / 'tests'],
       env : binding_env, depends : librsr, suite : 'bindings', timeout : 300)
else
  message('Python binding test skipped: no python3 with pytest (apt-get install python3-pytest)')
endif

luajit = find_program('luajit', required : false)
if luajit.found()
  test('luajit', luajit, args : [meson.current_source_dir() / 'lua' / 'test_rsr.lua'],
       env : binding_env, depends : librsr, suite : 'bindings', timeout : 300)
else
  message('LuaJIT binding test skipped: no luajit (apt-get install luajit)')
endif
