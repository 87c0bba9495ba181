haptos_test(simboard_checks_test
  SOURCES fault_injector_test.cpp expectations_test.cpp outputs_test.cpp tool_checks_test.cpp
  DEPS haptos_simboard_checks
  LABELS unit)
add_subdirectory(phantom)
