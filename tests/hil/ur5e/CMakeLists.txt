# HIL tests for the UR5e (issue 8): haptos-fw against haptos-ursim in lockstep, one CTest per
# scenario in sim/scenarios/ur5e/.
