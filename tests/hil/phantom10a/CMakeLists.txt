# HIL tests for the PHANToM 1.0A (issue 9): haptos-fw against haptos-simboard in lockstep, one
# CTest per scenario in sim/scenarios/phantom10a/.
file(GLOB _scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/sim/scenarios/phantom10a/*.toml)
foreach(_file IN LISTS _scenarios)
  get_filename_component(_name ${_file} NAME_WE)
  haptos_script_test(hil.phantom10a.${_name}
    COMMAND $<TARGET_FILE:haptos-simboard> ${_file} --quiet
            --out ${CMAKE_CURRENT_BINARY_DIR}/out/${_name}
    LABELS hil
    TIMEOUT 600)
endforeach()
