project('librsr', 'c', 'cpp',
  version : '0.3.0',
  license : 'MIT',
  meson_version : '>= 0.63',
  default_options : ['c_std=c99', 'cpp_std=c++17', 'warning_level=2',
                     'buildtype=debugoptimized', 'b_ndebug=if-release'])

# The soname is librsr.so.1 for the life of this ABI; it never follows the
# project version. Adding symbols is compatible; removing or changing one
# needs a new soname, a new version node in lib/librsr.sym and a new ABI
# baseline (tests/abi).
rsr_soversion = '1'

ver = meson.project_version().split('.')
version_conf = configuration_data()
version_conf.set('RSR_VERSION_MAJOR', ver[0])
version_conf.set('RSR_VERSION_MINOR', ver[1])
version_conf.set('RSR_VERSION_PATCH', ver[2])
version_conf.set('RSR_VERSION_STRING', meson.project_version())
version_h = configure_file(input : 'include/rsr-version.h.in',
                           output : 'rsr-version.h',
                           configuration : version_conf)

inc = include_directories('include', '.')

# pyproject.toml builds a wheel: the library and the Python binding only,
# the library inside the package, where the binding loads it from.
rsr_wheel = get_option('python_wheel')
if rsr_wheel
  rsr_wheel_py = import('python').find_installation(pure : false)
  rsr_wheel_dir = rsr_wheel_py.get_install_dir(subdir : 'librsr')
endif

subdir('lib')
if rsr_wheel
  subdir('bindings/python')
elif not meson.is_subproject()
  # A parent project that vendors librsr (subprojects/) gets the library
  # alone: rsr_dep and dependency('rsr').
  subdir('tools')
  subdir('bench')
  subdir('examples')
  subdir('fuzz')
  if get_option('tests').allowed()
    check_dep = dependency('check', required : get_option('tests'))
    if check_dep.found()
      subdir('tests')
    endif
  endif
  subdir('bindings')
  subdir('doc')
endif
