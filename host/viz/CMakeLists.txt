# The host visualizer (DESIGN §7): scenes as plain data, the OSMesa renderer, robots from URDF, and
# the haptos-viz program. See README.md for the snapshot procedure.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(urdfdom REQUIRED)
find_package(CLI11 REQUIRED)
find_library(HAPTOS_OSMESA_LIBRARY OSMesa)
find_path(HAPTOS_OSMESA_INCLUDE_DIR GL/osmesa.h)
if(NOT HAPTOS_OSMESA_LIBRARY OR NOT HAPTOS_OSMESA_INCLUDE_DIR)
  message(FATAL_ERROR "haptos: the visualizer needs OSMesa (Debian package libosmesa6-dev)")
endif()

haptos_host_library(haptos_viz
  SOURCES
    src/camera.cpp
    src/draw_list.cpp
    src/frame_setup.cpp
    src/gl_api.cpp
    src/gpu.cpp
    src/mesh_io.cpp
    src/osmesa_context.cpp
    src/overlay.cpp
    src/png_io.cpp
    src/post_pass.cpp
    src/renderer.cpp
    src/robot_scene.cpp
    src/scene.cpp
    src/shaders.cpp
    src/tessellate.cpp
    src/text.cpp
    src/urdf_robot.cpp
  DEPS Eigen3::Eigen)
target_include_directories(haptos_viz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(haptos_viz PRIVATE ${HAPTOS_OSMESA_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(haptos_viz PRIVATE ${HAPTOS_OSMESA_LIBRARY} PNG::PNG Freetype::Freetype
  ${urdfdom_LIBRARIES})

# Telemetry → scene: recordings, the live subscriber, the telemetry and wall scene builders and
# the names of the firmware's codes (the safety and tools headers, no firmware code is linked).
haptos_host_library(haptos_viz_telemetry
  SOURCES
    src/live.cpp
    src/replay.cpp
    src/telemetry_names.cpp
    src/telemetry_scene.cpp
    src/tool_params.cpp
    src/tool_scene.cpp
    src/wall_scene.cpp
  DEPS haptos_viz haptos_recording haptos_sim_link)
target_include_directories(haptos_viz_telemetry PRIVATE
  $<TARGET_PROPERTY:haptos_safety,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:haptos_tools,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:haptos_runtime,INTERFACE_INCLUDE_DIRECTORIES>)

# The tools' scenes (tool_scene.hpp, one source per tool). The tool libraries are linked for their
# parameter tables, names and (PHANToM) the teacher's circle; the shift pattern's geometry comes
# from its double twin. Nothing of them runs in a render but that.
target_sources(haptos_viz_telemetry PRIVATE
  src/coupling_scene.cpp
  src/dumbbell_scene.cpp
  src/phantom_scene.cpp
  src/shift_scene.cpp
  src/torus_scene.cpp)
target_link_libraries(haptos_viz_telemetry PUBLIC haptos_tool_torus haptos_tool_shift
  haptos_twin_shift haptos_tool_dumbbell haptos_tool_coupling haptos_tool_phantom)

# Command-line parsing is its own library so that the tests can check it without running a render.
haptos_host_library(haptos_viz_cli
  SOURCES cli/options.cpp cli/plot.cpp cli/robot_snapshot.cpp cli/subprocess.cpp
          cli/telemetry_run.cpp
  DEPS haptos_viz haptos_viz_telemetry haptos_telemetry_csv CLI11::CLI11)
target_include_directories(haptos_viz_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_compile_definitions(haptos_viz_cli PRIVATE
  HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
# GCC 12 reports a potential null dereference inside CLI11's inlined string splitting (a false
# positive in the library, as host/telemetry notes).
target_compile_options(haptos_viz_cli PRIVATE -Wno-null-dereference)

haptos_executable(haptos-viz SOURCES cli/main.cpp DEPS haptos_viz_cli)

# Frames per second of the robot scenes; with the other benchmarks in build/<preset>/bench/.
haptos_bench(bench_viz_render SOURCES bench/bench_render.cpp DEPS haptos_viz_cli)
haptos_bench(bench_viz_telemetry SOURCES bench/bench_telemetry.cpp DEPS haptos_viz_telemetry)
haptos_bench(bench_viz_tools SOURCES bench/bench_tools.cpp DEPS haptos_viz_telemetry)
foreach(bench bench_viz_render bench_viz_telemetry bench_viz_tools)
  if(TARGET ${bench})
    target_compile_definitions(${bench} PRIVATE
      HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
  endif()
endforeach()
