# HIL tests for the UR5e (issue 8): haptos-fw against haptos-ursim in lockstep, one CTest per
# scenario in sim/scenarios/ur5e/ (haptos_hil_scenarios, ../CMakeLists.txt). Each passes when
# haptos-ursim --scenario exits 0 (every [expect] held); a bad scenario is exit 2.
haptos_hil_scenarios(ur5e $<TARGET_FILE:haptos-ursim> --fw $<TARGET_FILE:haptos-fw> --scenario)
