# The API reference (doxygen, -Ddocs=enabled), the man page of rsr, and the
# tests that keep both honest: every public function documented, and
# `rsr render` writing valid PNG and SVG.

install_man('rsr.1')

doc_python = find_program('/usr/bin/python3', 'python3', required : false)
# doxygen also checks the header in the doc test whenever it is installed,
# -Ddocs or not; -Ddocs=enabled insists on it and builds the HTML.
doxygen = find_program('doxygen', required : false)
if get_option('docs').enabled() and not doxygen.found()
  error('-Ddocs=enabled needs doxygen (apt-get install doxygen)')
endif

doxy_conf = configuration_data()
doxy_conf.set('VERSION', meson.project_version())
doxy_conf.set('SRCDIR', meson.project_source_root())

if get_option('docs').enabled()
  html_conf = configuration_data()
  html_conf.merge_from(doxy_conf)
  html_conf.set('OUTPUT', meson.current_build_dir() / 'api')
  html_conf.set('GENERATE_XML', 'NO')
  html_conf.set('WARN_AS_ERROR', 'NO')
  html_conf.set('WARN_LOGFILE', '') # the build log shows them; the doc test judges them
  doxyfile = configure_file(input : 'Doxyfile.in', output : 'Doxyfile', configuration : html_conf)
  custom_target('api-html',
    input : [doxyfile, files('../include/rsr.h', 'api/mainpage.md', 'api/reference.md')],
    output : 'api',
    command : [doxygen, doxyfile],
    build_by_default : true,
    install : true,
    install_dir : get_option('datadir') / 'doc' / 'librsr')
endif

if doc_python.found()
  doc_check_args = [meson.current_source_dir() / 'api' / 'check-documented.py',
                    meson.project_source_root() / 'include' / 'rsr.h',
                    meson.current_source_dir() / 'api' / 'reference.md']
  if doxygen.found()
    # A second doxygen run of its own, so the test does not race the HTML build.
    check_conf = configuration_data()
    check_conf.merge_from(doxy_conf)
    check_conf.set('OUTPUT', meson.current_build_dir() / 'doc-check')
    check_conf.set('GENERATE_XML', 'NO')
    check_conf.set('WARN_AS_ERROR', 'NO')
    check_conf.set('WARN_LOGFILE', meson.current_build_dir() / 'doc-check' / 'doxygen-warnings.txt')
    check_doxyfile = configure_file(input : 'Doxyfile.in', output : 'Doxyfile-check',
                                    configuration : check_conf)
    doc_check_args += [doxygen.full_path(), check_doxyfile,
                       check_conf.get('WARN_LOGFILE')]
  endif
  test('documented', doc_python, args : doc_check_args, suite : ['doc', 'quick'])
  test('man-page', doc_python,
       args : [meson.current_source_dir() / 'api' / 'check-man.py', rsr_tool.full_path(),
               meson.current_source_dir() / 'rsr.1'],
       depends : rsr_tool, suite : 'doc')

  render_args = [meson.current_source_dir() / 'images' / 'check-render.py', rsr_tool.full_path(),
                 meson.project_source_root() / 'data' / 'maps']
  render_depends = [rsr_tool]
  if png_dep.found()
    png_readback = executable('png-readback', 'images/png-readback.c', dependencies : png_dep)
    render_args += png_readback.full_path()
    render_depends += png_readback
  endif
  test('render', doc_python, args : render_args, depends : render_depends, suite : 'doc',
       timeout : 120)
endif
