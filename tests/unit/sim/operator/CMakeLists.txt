# Tests of sim/operator: the reference path, the hand's spring-damper wrench, scripted and hand-off
# segments, the dead-man timeline and the script checks.
haptos_test(operator_model_test SOURCES operator_model_test.cpp DEPS haptos_sim_operator LABELS unit)
haptos_test(operator_script_test SOURCES operator_script_test.cpp DEPS haptos_sim_operator
  LABELS unit)
