# Tests of the host visualizer (host/viz) that need no OpenGL: robots from URDF against KDL, the
# scene builders, meshes, cameras, text layout, PNG files, the command line, and the renderer's
# GL-free parts (draw list, frame setup). The renders are tested in tests/snapshot (label
# snapshot), which only the host preset runs: llvmpipe's allocations look like leaks to ASan.
find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)
find_library(HAPTOS_KDL_PARSER_LIBRARY kdl_parser)
if(NOT HAPTOS_KDL_PARSER_LIBRARY)
  message(FATAL_ERROR "haptos: the visualizer tests need kdl_parser (Debian package libkdl-parser-dev)")
endif()

haptos_test(viz_unit_tests
  SOURCES urdf_robot_test.cpp robot_scene_test.cpp tessellate_test.cpp camera_test.cpp
          text_test.cpp png_io_test.cpp mesh_io_test.cpp cli_test.cpp draw_list_test.cpp
          frame_setup_test.cpp telemetry_input_test.cpp telemetry_scene_test.cpp
  DEPS haptos_viz haptos_viz_cli haptos_viz_telemetry ${HAPTOS_KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES}
       ${urdfdom_LIBRARIES}
  LABELS unit)
# draw_list and frame_setup are the renderer's internals, tested without OpenGL.
target_include_directories(viz_unit_tests PRIVATE ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS}
  ${PROJECT_SOURCE_DIR}/host/viz/src)
target_compile_definitions(viz_unit_tests PRIVATE
  HAPTOS_VIZ_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models"
  HAPTOS_VIZ_EXE="$<TARGET_FILE:haptos-viz>")
add_dependencies(viz_unit_tests haptos-viz)

# The tools' scene builders (host/viz/src/*_scene.cpp).
haptos_test(viz_tool_scene_tests
  SOURCES tool_scene_test.cpp
  DEPS haptos_viz_telemetry
  LABELS unit)
target_include_directories(viz_tool_scene_tests PRIVATE ${PROJECT_SOURCE_DIR}/host/viz/src)
target_compile_definitions(viz_tool_scene_tests PRIVATE
  HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")

# haptos-viz on recordings, end to end as a script (viz_cli_test.sh): outputs, errors, exit codes.
# Labelled snapshot, not unit: it renders with llvmpipe, which only the host preset runs (above).
haptos_executable(viz_make_test_recording SOURCES make_test_recording.cpp DEPS haptos_recording)
haptos_script_test(viz_cli_script
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viz_cli_test.sh $<TARGET_FILE:haptos-viz>
          $<TARGET_FILE:viz_make_test_recording> ${CMAKE_CURRENT_BINARY_DIR}
  LABELS snapshot
  TIMEOUT 120
  PASS_REGEX "viz_cli_test: all passed")
