# Benchmarks of firmware/robot: each kernel (FK, FK + Jacobians, RNEA, CRBA, M⁻¹ v) per robot, in
# fixed point, in the double twin (sim/model) and in orocos-KDL, on the same fixed-seed states.
if(NOT HAPTOS_BENCH OR NOT HAPTOS_PLATFORM STREQUAL "host")
  return()
endif()
find_package(orocos_kdl REQUIRED)
find_library(HAPTOS_KDL_PARSER_LIBRARY kdl_parser REQUIRED)
find_path(HAPTOS_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
haptos_bench(robot_bench
  SOURCES robot_bench.cpp
  DEPS haptos_robot haptos_model ${orocos_kdl_LIBRARIES} ${HAPTOS_KDL_PARSER_LIBRARY})
target_include_directories(robot_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/firmware/robot
                                               ${HAPTOS_KDL_PARSER_INCLUDE_DIR}
                                               ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(robot_bench PRIVATE HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
# dumbbell_step per contact mode, fixed point beside the double twin.
haptos_bench(dumbbell_bench SOURCES dumbbell_bench.cpp DEPS haptos_tool_dumbbell haptos_twin_dumbbell)
# The dumbbell tool's whole cycle per mode and its computed-torque law (issue 6: <= 5 µs).
haptos_bench(dumbbell_tool_bench SOURCES dumbbell_tool_bench.cpp DEPS haptos_tool_dumbbell)
# The PHANToM tools' cycle (tool step with FK, J, g; servo_step; board I/O) (issue 9: <= 2 µs).
haptos_bench(phantom_bench SOURCES phantom_bench.cpp
  DEPS haptos_tool_phantom haptos_servo_config haptos_phantom_core)
# The torus tool's cycle and its kernels (issue 5: <= 3 µs).
haptos_bench(torus_bench SOURCES torus_bench.cpp DEPS haptos_tool_torus)
# The shift tool's cycle (torus + pattern) and its Lamé kernels (issue 5: <= 3 µs).
haptos_bench(shift_bench SOURCES shift_bench.cpp DEPS haptos_tool_shift)
# The coupling tool's cycle and its parts (issue 8: <= 10 µs per 500 Hz cycle).
haptos_bench(coupling_bench SOURCES coupling_bench.cpp DEPS haptos_tool_coupling)
