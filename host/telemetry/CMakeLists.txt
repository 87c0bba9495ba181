# Telemetry recording (README.md here): the .htrec file format (haptos_recording, also used by the
# sim board to write its recording), haptos-record (UDP → .htrec) and haptos-export (.htrec → CSV).
find_package(CLI11 REQUIRED)
haptos_host_library(haptos_recording
  SOURCES src/recording.cpp
  DEPS haptos::shared)
target_include_directories(haptos_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

haptos_host_library(haptos_telemetry_csv
  SOURCES src/csv_export.cpp
  DEPS haptos_recording)

haptos_executable(haptos-record
  SOURCES src/record_main.cpp
  DEPS haptos_recording haptos_sim_link CLI11::CLI11)
haptos_executable(haptos-export
  SOURCES src/export_main.cpp
  DEPS haptos_telemetry_csv CLI11::CLI11)
# GCC 12 reports a potential null dereference inside CLI11's inlined string splitting (a false
# positive in the library, not in our code).
target_compile_options(haptos-record PRIVATE -Wno-null-dereference)
target_compile_options(haptos-export PRIVATE -Wno-null-dereference)
