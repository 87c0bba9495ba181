# Snapshot tests (label snapshot): fixed scenes rendered offscreen and compared with the golden
# PNGs in tests/snapshots/ under the metric in snapshot.hpp, plus the renderer's own properties.
# Regenerate goldens on purpose: HAPTOS_UPDATE_SNAPSHOTS=1 ctest -L snapshot -j1 (host/viz/README.md).
haptos_host_library(haptos_snapshot
  SOURCES snapshot.cpp scenes.cpp
  DEPS haptos_viz haptos_viz_cli haptos_viz_telemetry GTest::gtest)
target_compile_definitions(haptos_snapshot PRIVATE
  HAPTOS_SNAPSHOT_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/snapshots"
  HAPTOS_SNAPSHOT_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/snapshot-output"
  HAPTOS_VIZ_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/unit/host/viz/data")

haptos_test(viz_snapshot_tests
  SOURCES snapshot_test.cpp compare_test.cpp render_test.cpp
  DEPS haptos_snapshot
  LABELS snapshot)
target_compile_definitions(viz_snapshot_tests PRIVATE
  HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models"
  HAPTOS_VIZ_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/unit/host/viz/data"
  HAPTOS_VIZ_EXE="$<TARGET_FILE:haptos-viz>")
add_dependencies(viz_snapshot_tests haptos-viz)

# The virtual tools' goldens.
haptos_test(viz_tool_snapshot_tests
  SOURCES tool_snapshot_test.cpp tool_scenes.cpp
  DEPS haptos_snapshot
  LABELS snapshot)
target_compile_definitions(viz_tool_snapshot_tests PRIVATE
  HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
