haptos_test(scenario_parse_test
  SOURCES scenario_parse_test.cpp scenario_path_test.cpp shipped_scenarios_test.cpp
          scenario_phantom_test.cpp
  DEPS haptos::haptos_sim_scenario
  LABELS unit)
target_compile_definitions(scenario_parse_test PRIVATE
  HAPTOS_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/sim/scenarios/puma560"
  HAPTOS_PHANTOM_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/sim/scenarios/phantom10a")
