# haptos — one CMake tree for the firmware, the boards, the sim board, the host tools and the tests.
# Configure through CMakePresets.json (host, host-asan, cortex-m4, cortex-m7, aarch64-linux).
cmake_minimum_required(VERSION 3.25)
project(haptos VERSION 0.1.0 LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/toolchain/modules)
include(HaptosPlatform)   # HAPTOS_PLATFORM: host | linux-cross | mcu, and the board
include(HaptosHelpers)    # haptos_firmware_library, haptos_test, haptos_bench, haptos_fuzz_target, ...

# About eighty test programs link the same static libraries; lld links them in a fraction of GNU
# ld's time (DEVELOPERS.md lists it). Host builds only: the cross GCC drivers look for their own ld.
if(HAPTOS_PLATFORM STREQUAL "host")
  find_program(HAPTOS_LLD ld.lld)
  if(HAPTOS_LLD)
    add_link_options(-fuse-ld=lld)
  else()
    message(STATUS "haptos: ld.lld not found, linking with the default linker (slower)")
  endif()
endif()

option(HAPTOS_TESTS "Build the tests" ON)
option(HAPTOS_BENCH "Build the benchmarks (host only)" ON)
option(HAPTOS_FUZZ "Build fuzz targets with libFuzzer (clang only)" OFF)
option(HAPTOS_SNAPSHOT_TESTS "Build the snapshot tests (label snapshot; host only)" ON)
# Native tools only: used when a cross build needs generators that run on the build machine.
option(HAPTOS_TOOLS_ONLY "Build only the native code generators" OFF)

if(HAPTOS_TOOLS_ONLY)
  add_subdirectory(shared)
  add_subdirectory(sim/model)
  add_subdirectory(host/tools)
  return()
endif()

if(HAPTOS_TESTS AND NOT HAPTOS_PLATFORM STREQUAL "mcu")
  enable_testing()
  include(HaptosGTest)
endif()
if(HAPTOS_PLATFORM STREQUAL "mcu")
  enable_testing()
endif()

include(HaptosNativeTools) # generators run on the build machine, also when cross compiling

add_subdirectory(shared)
add_subdirectory(firmware)
add_subdirectory(boards)
if(HAPTOS_PLATFORM STREQUAL "host")
  add_subdirectory(sim)
  add_subdirectory(host)
endif()
if(HAPTOS_TESTS)
  add_subdirectory(tests)
endif()
