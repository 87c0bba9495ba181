# Small helpers that keep each CMakeLists.txt short. Every target in the tree is made by one of these.
include_guard(GLOBAL)

# Warnings for all our own code; firmware code adds the freestanding rules on top.
set(HAPTOS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wcast-align -Wnon-virtual-dtor
    -Wold-style-cast -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)

# DESIGN §3: C++20 freestanding subset, no exceptions, no RTTI, warnings are errors, and no silent
# float promotion (the firmware computes in fixed point only).
set(HAPTOS_FIRMWARE_FLAGS -fno-exceptions -fno-rtti -fno-threadsafe-statics -Werror
    -Wdouble-promotion -Wvla)

function(_haptos_common target)
  target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${HAPTOS_WARNINGS}>)
endfunction()

# haptos_firmware_library(<name> [SOURCES ...] [DEPS ...])
# A library that goes into the firmware image. Header-only when it has no sources.
function(haptos_firmware_library name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  if(A_SOURCES)
    add_library(${name} STATIC ${A_SOURCES})
    _haptos_common(${name})
    target_compile_options(${name} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${HAPTOS_FIRMWARE_FLAGS}>)
    target_link_libraries(${name} PUBLIC ${A_DEPS})
    set_property(GLOBAL APPEND PROPERTY HAPTOS_FIRMWARE_LIBS ${name})
  else()
    add_library(${name} INTERFACE)
    target_link_libraries(${name} INTERFACE ${A_DEPS})
  endif()
  add_library(haptos::${name} ALIAS ${name})
endfunction()

# haptos_host_library(<name> SOURCES ... [DEPS ...]) — host-side code (sim, host tools): exceptions allowed.
function(haptos_host_library name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${A_SOURCES})
  _haptos_common(${name})
  target_link_libraries(${name} PUBLIC ${A_DEPS})
  add_library(haptos::${name} ALIAS ${name})
endfunction()

# haptos_executable(<name> SOURCES ... [DEPS ...] [FIRMWARE]) — a program; FIRMWARE applies the
# firmware rules to its own sources too.
function(haptos_executable name)
  cmake_parse_arguments(A "FIRMWARE" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  _haptos_common(${name})
  if(A_FIRMWARE)
    target_compile_options(${name} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${HAPTOS_FIRMWARE_FLAGS}>)
  endif()
  target_link_libraries(${name} PRIVATE ${A_DEPS})
endfunction()

# haptos_test_support: linked into every test program as an object (a static library would drop
# it: nothing references its initializer). tests/support/private_tmpdir.cpp gives each test process
# a temporary directory of its own (TEST_TMPDIR, TMPDIR). It also carries the precompiled header
# the test programs reuse. Made on the first haptos_test() call.
function(_haptos_test_support)
  if(TARGET haptos_test_support)
    return()
  endif()
  add_library(haptos_test_support OBJECT ${PROJECT_SOURCE_DIR}/tests/support/private_tmpdir.cpp)
  _haptos_common(haptos_test_support)
  target_link_libraries(haptos_test_support PRIVATE GTest::gtest)
  target_precompile_headers(haptos_test_support PRIVATE <gtest/gtest.h> <cmath> <cstdint> <string>
                            <vector> <array> <algorithm>)
endfunction()

# haptos_test(<name> SOURCES ... [DEPS ...] LABELS unit|hil|snapshot|cross|fuzz [TIMEOUT s])
# A GoogleTest program; each TEST becomes one CTest test carrying the labels. In cross builds the
# tests run through CMAKE_CROSSCOMPILING_EMULATOR (qemu-aarch64).
function(haptos_test name)
  cmake_parse_arguments(A "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT A_LABELS)
    message(FATAL_ERROR "haptos_test(${name}): LABELS is required (unit, hil, snapshot, cross, fuzz)")
  endif()
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 300)
  endif()
  _haptos_test_support()
  add_executable(${name} ${A_SOURCES})
  _haptos_common(${name})
  target_link_libraries(${name} PRIVATE ${A_DEPS} haptos_test_support GTest::gtest GTest::gtest_main)
  # GoogleTest's header costs about a second per translation unit; it is parsed once, in the
  # support object's precompiled header, for all test programs (same flags everywhere: tests add
  # no compile options of their own).
  target_precompile_headers(${name} REUSE_FROM haptos_test_support)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS "${A_LABELS}" TIMEOUT ${A_TIMEOUT}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# haptos_script_test(<name> COMMAND ... LABELS ... [TIMEOUT s] [PASS_REGEX re]) — a test that is a command.
function(haptos_script_test name)
  cmake_parse_arguments(A "" "TIMEOUT;PASS_REGEX" "COMMAND;LABELS" ${ARGN})
  add_test(NAME ${name} COMMAND ${A_COMMAND})
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${A_LABELS}" TIMEOUT ${A_TIMEOUT})
  if(A_PASS_REGEX)
    set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${A_PASS_REGEX}")
  endif()
endfunction()

# haptos_bench(<name> SOURCES ... [DEPS ...]) — a Google Benchmark program, run by `./haptos bench`.
function(haptos_bench name)
  if(NOT HAPTOS_BENCH OR NOT HAPTOS_PLATFORM STREQUAL "host")
    return()
  endif()
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  find_package(benchmark REQUIRED)
  add_executable(${name} ${A_SOURCES})
  _haptos_common(${name})
  target_link_libraries(${name} PRIVATE ${A_DEPS} benchmark::benchmark benchmark::benchmark_main)
  set_property(GLOBAL APPEND PROPERTY HAPTOS_BENCHMARKS ${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

# haptos_fuzz_target(<name> SOURCES ... [DEPS ...] [CORPUS dir] [SECONDS n])
# The sources define LLVMFuzzerTestOneInput. With HAPTOS_FUZZ (clang, the host-asan preset) this is
# a libFuzzer binary and the test fuzzes for SECONDS (fixed seed); otherwise it is linked with a
# replay driver that runs the corpus plus a fixed-seed batch of random and mutated inputs.
function(haptos_fuzz_target name)
  cmake_parse_arguments(A "" "CORPUS;SECONDS" "SOURCES;DEPS" ${ARGN})
  if(NOT A_SECONDS)
    set(A_SECONDS 30)
  endif()
  add_executable(${name} ${A_SOURCES})
  _haptos_common(${name})
  target_link_libraries(${name} PRIVATE ${A_DEPS})
  if(HAPTOS_FUZZ)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/${name}.corpus)
    add_test(NAME ${name}
      COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
        $<TARGET_FILE:${name}> -seed=1 -max_total_time=${A_SECONDS} -print_final_stats=1
        -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- ${work} ${A_CORPUS})
    file(MAKE_DIRECTORY ${work})
  else()
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
    add_test(NAME ${name} COMMAND ${name} ${A_CORPUS})
  endif()
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

# haptos_cortex_m4f_compile_test(<name> SOURCE tu.cpp) — compiles a translation unit of firmware
# headers for Cortex-M4F with the firmware flags and fails if it references an allocator, the
# exception runtime or a soft-float double routine (HaptosCheckCortexM4F.cmake). Runs in every
# non-MCU build where the bare-metal compiler is installed (labels unit and cross).
function(haptos_cortex_m4f_compile_test name)
  cmake_parse_arguments(A "" "SOURCE" "" ${ARGN})
  find_program(HAPTOS_ARM_NONE_EABI_GXX arm-none-eabi-g++)
  find_program(HAPTOS_ARM_NONE_EABI_NM arm-none-eabi-nm)
  if(NOT HAPTOS_ARM_NONE_EABI_GXX OR NOT HAPTOS_ARM_NONE_EABI_NM OR HAPTOS_PLATFORM STREQUAL "mcu")
    return()
  endif()
  haptos_script_test(${name}_cortex_m4f
    COMMAND ${CMAKE_COMMAND} -DNAME=${name}
      -DCXX=${HAPTOS_ARM_NONE_EABI_GXX} -DNM=${HAPTOS_ARM_NONE_EABI_NM}
      -DSOURCE=${A_SOURCE} -DINCLUDE=${PROJECT_SOURCE_DIR}/shared/include
      -DOBJECT=${CMAKE_CURRENT_BINARY_DIR}/${name}_cortex_m4f.o
      -P ${PROJECT_SOURCE_DIR}/toolchain/modules/HaptosCheckCortexM4F.cmake
    LABELS unit cross
    PASS_REGEX "${name}: Cortex-M4F ok")
endfunction()

# add_subdirectory for each listed folder that has a CMakeLists.txt (folders that grow in
# parallel work appear one by one).
function(haptos_add_present_subdirectories)
  foreach(dir IN LISTS ARGN)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()
