# Fuzz targets. By default each links fuzz/replay-main.c and runs its seed
# corpus (fuzz/corpus/<target>/) once as a meson test, under whatever
# sanitizer or wrapper the build uses. With -Dfuzzing=true (clang only) they
# link libFuzzer instead; .ci/steps/50-fuzz.sh runs them that way. The
# targets link the static internals rather than librsr.so: same code, and a
# clang sanitizer build cannot link the shared library (its explicit
# -Wl,--no-undefined rejects the sanitizer runtime's symbols).
fuzz_cc = meson.get_compiler('c')
fuzz_m_dep = fuzz_cc.find_library('m', required : false)
fuzz_oracle = files('../tests/oracle.c')
fuzz_inc = include_directories('../tests')

fuzz_targets = {
  'parse' : files('fuzz-parse.c'),
  'api' : files('fuzz-api.c'),
}

if get_option('fuzzing')
  if fuzz_cc.get_id() != 'clang'
    error('-Dfuzzing=true needs clang (CC=clang CXX=clang++)')
  endif
  fuzz_main = []
  fuzz_args = ['-fsanitize=fuzzer']
  # Replay the seed corpus only; the CI step does the real fuzzing.
  fuzz_test_args = ['-runs=0']
else
  fuzz_main = files('replay-main.c')
  fuzz_args = []
  fuzz_test_args = []
endif

foreach name, src : fuzz_targets
  exe = executable('fuzz-' + name, src, fuzz_main, fuzz_oracle,
    include_directories : fuzz_inc,
    dependencies : [rsr_core_dep, thread_dep, fuzz_m_dep],
    c_args : fuzz_args,
    link_args : fuzz_args)
  test('fuzz-' + name, exe,
    args : fuzz_test_args + [meson.current_source_dir() / 'corpus' / name],
    suite : ['fuzz', 'quick'],
    timeout : 300)
endforeach
