# Tests of firmware/robot (label unit): the fixed-point kinematics and dynamics against the
# double twin, the drive terms against their definitions, the operational-space helpers and the
# on-target model check (natively and under qemu-aarch64); against KDL, the model generator and
# the kernels' general-frame paths (build machine only).
#
# The twin's reference results come from haptos-model-reference (host/tools/modelgen), run on
# the build machine: the twin needs urdfdom and toml++, which the cross sysroots do not have.
get_property(_drive_files GLOBAL PROPERTY HAPTOS_ROBOT_DRIVE_FILES)
set(_reference_dir ${CMAKE_CURRENT_BINARY_DIR}/reference)
# Issue 3: at least 10 000 random states per robot, fixed seed.
set(_reference_states 10000)
get_property(_reference_seed GLOBAL PROPERTY HAPTOS_ROBOT_REFERENCE_SEED)
set(_reference_files "")
set(_model_files "")
foreach(_drive IN LISTS _drive_files)
  # The drive file of robot R is R.drive.toml; the reference file is named after the robot.
  get_filename_component(_name ${_drive} NAME)
  string(REPLACE ".drive.toml" "" _robot ${_name})
  list(APPEND _reference_files ${_reference_dir}/${_robot}.ref)
  get_filename_component(_dir ${_drive} DIRECTORY)
  list(APPEND _model_files ${_drive} ${_dir}/${_robot}.urdf)
endforeach()
haptos_native_tool(_reference_tool haptos-model-reference)
file(GLOB _reference_inputs CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/host/tools/modelgen/*.cpp
     ${PROJECT_SOURCE_DIR}/host/tools/modelgen/include/haptos/modelgen/*.hpp
     ${PROJECT_SOURCE_DIR}/sim/model/src/*.cpp)
add_custom_command(
  OUTPUT ${_reference_files}
  COMMAND ${_reference_tool} --out-dir ${_reference_dir} --states ${_reference_states}
          --seed ${_reference_seed} ${_drive_files}
  DEPENDS ${_reference_tool_DEPENDS} ${_reference_inputs} ${_model_files}
  COMMENT "Writing the double twin's reference states of the robots"
  VERBATIM)
add_custom_target(robot_reference_files DEPENDS ${_reference_files})

# On every platform: against the twin's reference, the drive terms, the operational-space helpers
# and the on-target model check. They read the reference files (plain structs, reference_set.hpp).
haptos_test(robot_unit_test
  SOURCES twin_comparison_test.cpp drive_terms_test.cpp operational_space_test.cpp
          model_check_test.cpp
  DEPS haptos_robot
  LABELS unit)
target_include_directories(robot_unit_test PRIVATE ${PROJECT_SOURCE_DIR}/host/tools/modelgen/include)
target_compile_definitions(robot_unit_test PRIVATE HAPTOS_ROBOT_REFERENCE_DIR="${_reference_dir}")
add_dependencies(robot_unit_test robot_reference_files)

# Against KDL: the build machine only (no KDL in the cross sysroots). kdl_parser's CMake package
# needs ROS's ament tooling, so its library and headers are found directly.
if(HAPTOS_PLATFORM STREQUAL "host")
  find_package(orocos_kdl REQUIRED)
  find_library(HAPTOS_KDL_PARSER_LIBRARY kdl_parser REQUIRED
    DOC "URDF -> KDL for the oracle tests (apt-get install libkdl-parser-dev)")
  find_path(HAPTOS_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
  haptos_test(robot_kdl_test
    SOURCES kdl_comparison_test.cpp
    DEPS haptos_robot haptos_model ${orocos_kdl_LIBRARIES} ${HAPTOS_KDL_PARSER_LIBRARY}
    LABELS unit)
  target_include_directories(robot_kdl_test PRIVATE ${PROJECT_SOURCE_DIR}/host/tools/modelgen/include
                                                    ${HAPTOS_KDL_PARSER_INCLUDE_DIR}
                                                    ${orocos_kdl_INCLUDE_DIRS})

  # The generator itself and the kernels' paths the three robots do not take (both need the
  # loader, hence the build machine).
  haptos_test(robot_host_test
    SOURCES modelgen_test.cpp general_model_test.cpp
    DEPS haptos_robot haptos_modelgen
    LABELS unit)
  foreach(_test robot_kdl_test robot_host_test)
    target_compile_definitions(${_test} PRIVATE
      HAPTOS_ROBOT_REFERENCE_DIR="${_reference_dir}"
      HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
    add_dependencies(${_test} robot_reference_files)
  endforeach()
  target_include_directories(robot_host_test PRIVATE ${PROJECT_SOURCE_DIR}/host/tools/modelgen/include)
endif()
