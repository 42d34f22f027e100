# SPDX-License-Identifier: MIT
# A CMake project using an installed librsr, as the README shows it; built
# by tests/install/cmake.sh. RSR_CONSUMER is consumer.c beside this folder.
cmake_minimum_required(VERSION 3.13)
project(rsr_cmake_consumer C)

find_package(rsr 0.1 REQUIRED)

add_executable(consumer "${RSR_CONSUMER}")
target_link_libraries(consumer PRIVATE rsr::rsr)
if(TARGET rsr::rsr_static)
  add_executable(consumer-static "${RSR_CONSUMER}")
  target_link_libraries(consumer-static PRIVATE rsr::rsr_static)
endif()
