# Tests of firmware/tools/dumbbell (label unit): every *_test.cpp here (globbed). Those named
# *_twin_test.cpp compare against the double twin of the robot (sim/model, loaded from the URDF and
# drive files: urdfdom and toml++), hence the build machine only.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB _twin_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_twin_test.cpp)
if(_twin_tests)
  list(REMOVE_ITEM _tests ${_twin_tests})
endif()
if(_tests)
  haptos_test(tool_dumbbell_test
    SOURCES ${_tests}
    DEPS haptos_tool_dumbbell
    LABELS unit)
endif()
if(_twin_tests AND HAPTOS_PLATFORM STREQUAL "host")
  haptos_test(tool_dumbbell_twin_test
    SOURCES ${_twin_tests}
    DEPS haptos_tool_dumbbell haptos_model
    LABELS unit)
  target_include_directories(tool_dumbbell_twin_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(tool_dumbbell_twin_test PRIVATE
    HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
endif()
