# The Python package inside a wheel (-Dpython_wheel=true, from
# pyproject.toml): the sources beside the shared library, which
# librsr/_lib.py loads from its own folder.
rsr_wheel_py.install_sources(files('librsr/__init__.py', 'librsr/_errors.py',
                                   'librsr/_lib.py', 'librsr/_map.py'),
                             subdir : 'librsr', pure : false)
