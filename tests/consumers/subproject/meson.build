# SPDX-License-Identifier: MIT
# A project vendoring librsr in subprojects/librsr, as the README shows it;
# built by tests/consumers/subproject.sh with tests/install/consumer.c.
project('rsr-subproject-consumer', 'c', default_options : ['c_std=c99', 'warning_level=2'])

rsr_dep = dependency('rsr', version : '>= 0.1', fallback : ['librsr', 'rsr_dep'])
executable('consumer', 'consumer.c', dependencies : rsr_dep)
