# The includes inside lib/ go only down its layers (lib/LAYERS) and close
# no cycle; the two small trees beside the script show it catches both.
python3 = find_program('python3')
check_layers = files('check-layers.py')
test('layers', python3, args : [check_layers, meson.project_source_root() / 'lib'],
     suite : ['layers', 'quick'])
test('layers-catches-upward', python3,
     args : [check_layers, meson.current_source_dir() / 'upward', '--expect', 'goes up'],
     suite : ['layers', 'quick'])
test('layers-catches-cycle', python3,
     args : [check_layers, meson.current_source_dir() / 'cycle', '--expect', 'a cycle'],
     suite : ['layers', 'quick'])
