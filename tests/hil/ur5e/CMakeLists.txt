# HIL tests for the UR5e (issue 8): haptos-fw against haptos-ursim in lockstep, one CTest per
# scenario in sim/scenarios/ur5e/.
# Each passes when haptos-ursim --scenario exits 0 (every [expect] held); a bad scenario is exit 2.
file(GLOB _ur_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/sim/scenarios/ur5e/*.toml)
foreach(_file IN LISTS _ur_scenarios)
  get_filename_component(_name ${_file} NAME_WE)
  haptos_script_test(hil.ur5e.${_name}
    COMMAND $<TARGET_FILE:haptos-ursim> --scenario ${_file} --fw $<TARGET_FILE:haptos-fw> --quiet
            --out ${CMAKE_CURRENT_BINARY_DIR}/out/${_name}
    LABELS hil
    TIMEOUT 300)
endforeach()
