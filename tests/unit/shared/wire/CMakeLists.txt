# Tests of the wire protocol (shared/include/haptos/wire): CRC-32C, COBS, stream framing, every
# frame kind's codec, corruption handling, and the README layout tables against the code.
haptos_test(wire_unit_tests
  SOURCES crc32c_test.cpp cobs_test.cpp stream_test.cpp frame_codec_test.cpp corruption_test.cpp
          layout_readme_test.cpp port_frames_test.cpp
  DEPS haptos::shared
  LABELS unit)
target_compile_definitions(wire_unit_tests PRIVATE
  HAPTOS_WIRE_README="${PROJECT_SOURCE_DIR}/shared/include/haptos/wire/README.md")

# Own program: it replaces the global operator new to count allocations.
haptos_test(wire_no_alloc_test SOURCES no_alloc_test.cpp DEPS haptos::shared LABELS unit)

# The headers are firmware code: they must compile for Cortex-M4F with the firmware flags
# (DESIGN §3), evaluate their constexpr checks there, and reference no allocator or exception
# runtime. Runs wherever the bare-metal compiler is installed.
haptos_cortex_m4f_compile_test(wire_headers SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/cortex_m4f_tu.cpp)
