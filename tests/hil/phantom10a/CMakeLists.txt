# HIL tests for the PHANToM 1.0A (issue 9): haptos-fw against haptos-simboard in lockstep, one
# CTest per scenario in sim/scenarios/phantom10a/ (haptos_hil_scenarios, ../CMakeLists.txt).
haptos_hil_scenarios(phantom10a $<TARGET_FILE:haptos-simboard>)
