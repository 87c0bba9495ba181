# Tests of firmware/tools (label unit). The wall's force law and parameter checks need no model and
# run on every platform; the torques of both tools against the double twin (sim/model, loaded from
# the URDF and drive files) need urdfdom and toml++, hence the build machine only.
haptos_test(tools_wall_test
  SOURCES wall_tool_test.cpp
  DEPS haptos_tools
  LABELS unit)

if(HAPTOS_PLATFORM STREQUAL "host")
  haptos_test(tools_twin_test
    SOURCES gravity_tool_test.cpp wall_twin_test.cpp
    DEPS haptos_tools haptos_model
    LABELS unit)
  target_compile_definitions(tools_twin_test PRIVATE
    HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
endif()

haptos_add_present_subdirectories(torus shift dumbbell coupling phantom)
