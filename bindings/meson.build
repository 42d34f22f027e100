# Bindings, tested with the real interpreters against the library just built.
# A missing interpreter (or pytest) skips its test with a message instead of
# failing the build: a distribution builder may have neither.

# The Lua bindings' view of rsr.h (declarations for the LuaJIT FFI, enum
# names for both), generated from the header so that nothing copies it.
lua_api = custom_target('lua-api',
  input : ['lua/gen-cdef.py', meson.project_source_root() / 'include' / 'rsr.h'],
  output : ['rsr_cdef.lua', 'rsr-enums.h'],
  command : [import('python').find_installation(), '@INPUT0@', '@INPUT1@', '@OUTPUT0@', '@OUTPUT1@'],
  build_by_default : true,
  install : true, install_dir : [get_option('datadir') / 'lua' / '5.1', false])

# Every function of rsr.h has a binding in C#, Python and Lua: read from the
# header (in any order or grouping), checked against each binding's source.
# The self-test shows the check finds a function added to a copy of the
# header, for every binding, and passes on one regrouped.
coverage_py = import('python').find_installation()
coverage_header = meson.project_source_root() / 'include' / 'rsr.h'
test('binding-coverage', coverage_py,
     args : [files('check-coverage.py'), '--header', coverage_header,
             '--bindings', meson.current_source_dir()],
     suite : ['bindings', 'abi', 'quick'], timeout : 60)
test('binding-coverage-self-test', coverage_py,
     args : [files('check-coverage.py'), '--self-test', '--header', coverage_header,
             '--bindings', meson.current_source_dir()],
     suite : ['bindings', 'abi', 'quick'], timeout : 60)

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
  luajit_env = binding_env
  luajit_env.set('LUA_PATH', meson.current_source_dir() / 'lua' / '?.lua;'
                 + meson.current_build_dir() / '?.lua;;')
  test('luajit', luajit, args : [meson.current_source_dir() / 'lua' / 'test_rsr.lua'],
       env : luajit_env, depends : [librsr, lua_api], suite : 'bindings', timeout : 300)
else
  message('LuaJIT binding test skipped: no luajit (apt-get install luajit)')
endif

# The Lua 5.4 C module (optional): the same `rsr` module for interpreters
# without an FFI, run through the same test script.
lua54_dep = dependency('lua5.4', 'lua-5.4', required : false)
lua54 = find_program('lua5.4', required : false)
if lua54_dep.found()
  lua54_module = shared_module('rsr', 'lua/rsr54.c', lua_api[1], name_prefix : '',
    dependencies : [lua54_dep, rsr_dep],
    install : true, install_dir : 'lib' / 'lua' / '5.4')
  if lua54.found()
    lua54_env = binding_env
    lua54_env.set('LUA_CPATH', meson.current_build_dir() / '?.so')
    test('lua5.4', lua54, args : [meson.current_source_dir() / 'lua' / 'test_rsr.lua'],
         env : lua54_env, depends : lua54_module, suite : 'bindings', timeout : 300)
  endif
else
  message('Lua 5.4 C module not built: no lua5.4 development files (apt-get install liblua5.4-dev)')
endif

# Installed where the interpreters look under the prefix: LuaJIT's
# share/lua/5.1 and Python's site-packages.
install_data('lua/rsr.lua', install_dir : get_option('datadir') / 'lua' / '5.1')
pymod = import('python')
py_install = pymod.find_installation('/usr/bin/python3', required : false)
if py_install.found()
  py_install.install_sources(files('python/librsr/__init__.py', 'python/librsr/_errors.py',
                                   'python/librsr/_lib.py', 'python/librsr/_map.py'),
                             subdir : 'librsr', pure : true)
endif

# C# (bindings/csharp): the P/Invoke binding compiled with Mono's mcs into
# Librsr.dll (with Librsr.dll.config mapping "rsr" to librsr.so.1), and its
# test run by mono against the library just built.
mcs = find_program('mcs', required : false)
mono = find_program('mono', required : false)
if mcs.found() and mono.found()
  csharp_dll = custom_target('csharp-dll',
    input : 'csharp/Librsr.cs', output : 'Librsr.dll',
    command : [mcs, '-nologo', '-warnaserror+', '-target:library', '-out:@OUTPUT@', '@INPUT@'],
    build_by_default : true)
  csharp_config = configure_file(input : 'csharp/Librsr.dll.config', output : 'Librsr.dll.config',
                                 copy : true)
  csharp_test = custom_target('csharp-test',
    input : ['csharp/tests/TestLibrsr.cs', csharp_dll], output : 'TestLibrsr.exe',
    command : [mcs, '-nologo', '-warnaserror+', '-r:@INPUT1@', '-out:@OUTPUT@', '@INPUT0@'],
    build_by_default : true)
  csharp_env = environment()
  csharp_env.set('LD_LIBRARY_PATH', meson.project_build_root() / 'lib')
  csharp_env.set('MONO_PATH', meson.current_build_dir())
  test('csharp', mono, args : [csharp_test, meson.project_source_root() / 'data' / 'maps'],
       env : csharp_env, depends : [librsr, csharp_dll, csharp_test], suite : 'bindings',
       timeout : 120)
else
  test('csharp', find_program('bash'),
       args : ['-c', 'echo "SKIP: no mcs/mono (apt-get install mono-mcs mono-runtime)"; exit 77'],
       suite : 'bindings')
endif
