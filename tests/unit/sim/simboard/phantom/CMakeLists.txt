haptos_test(simboard_phantom_checks_test
  SOURCES phantom_checks_test.cpp
  DEPS haptos_simboard_checks haptos_twin_phantom
  LABELS unit)
