# haptos_sim_scenario: the scenario TOML schema and its validating parser (sim/scenarios/README.md).
# Host side (exceptions allowed). The fault-code names come from the firmware's safety library.
find_package(tomlplusplus REQUIRED)

haptos_host_library(haptos_sim_scenario
  SOURCES
    src/expect.cpp
    src/names.cpp
    src/parse.cpp
    src/table_reader.cpp
    src/timeline.cpp)
target_include_directories(haptos_sim_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haptos_sim_scenario PRIVATE tomlplusplus::tomlplusplus haptos::haptos_safety
                                                  haptos_servo_config)
