# HIL tests (issue 4): haptos-fw (the unchanged firmware process) against haptos-simboard in
# lockstep, one CTest per shipped scenario; each passes when every [expect] of its scenario holds
# (the sim board's exit status). Plus the bad-scenario and bad-flag tests, which run nothing.
#
# haptos_hil_scenarios(<robot> <runner command...>): one CTest hil.<robot>.<name> per
# sim/scenarios/<robot>/<name>.toml, running `<runner command...> FILE --quiet --out DIR`
# (the sim board's and haptos-ursim's common flags; both exit 0 only when every check holds).
function(haptos_hil_scenarios robot)
  file(GLOB _files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/sim/scenarios/${robot}/*.toml)
  foreach(_file IN LISTS _files)
    get_filename_component(_name ${_file} NAME_WE)
    haptos_script_test(hil.${robot}.${_name}
      COMMAND ${ARGN} ${_file} --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/out/${_name}
      LABELS hil
      TIMEOUT 600)
  endforeach()
endfunction()

haptos_hil_scenarios(puma560 $<TARGET_FILE:haptos-simboard>)

# name | file in bad/ | what the one stderr line must say
set(_bad
  "unknown-key|unknown-key.toml|unknown-key.toml:5:15: scenario.duration_ms: unknown key \\(did you mean 'duration_s'\\?\\)$"
  "out-of-range|out-of-range.toml|out-of-range.toml:5:11: scenario.rate_Hz: 8000 is outside \\[1000, 4000\\]$"
  "overlapping-deadman|overlapping-deadman.toml|overlapping-deadman.toml:14:8: deadman\\[1\\].t0_s: overlaps"
  "unknown-tool-param|unknown-tool-param.toml|unknown-tool-param.toml:10:22: tool.params.stiffness_N_per_mm: not a parameter of tool 'wall'"
  "syntax-error|syntax-error.toml|syntax-error.toml:2:[0-9]+: "
  "fault-without-fault|fault-without-fault.toml|fault-without-fault.toml:9:1: expect: fault checks need at least one \\[\\[fault\\]\\]")
foreach(_entry IN LISTS _bad)
  string(REPLACE "|" ";" _parts "${_entry}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _file)
  list(GET _parts 2 _regex)
  haptos_script_test(hil.bad_scenario.${_name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenario_test.sh $<TARGET_FILE:haptos-simboard>
            ${CMAKE_CURRENT_SOURCE_DIR}/bad/${_file} "^haptos-simboard: .*${_regex}"
    LABELS hil
    TIMEOUT 60)
endforeach()

haptos_script_test(hil.bad_flags
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_flag_test.sh $<TARGET_FILE:haptos-simboard>
          ${PROJECT_SOURCE_DIR}/sim/scenarios/puma560/gravity-hold.toml
  LABELS hil
  TIMEOUT 60)

# Two lockstep runs of a scenario with an injected fault and F/T noise: identical ground truth.
haptos_script_test(hil.lockstep_determinism
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.sh $<TARGET_FILE:haptos-simboard>
          ${PROJECT_SOURCE_DIR}/sim/scenarios/puma560/fault-encoder-glitch.toml
          ${CMAKE_CURRENT_BINARY_DIR}/out/determinism
  LABELS hil
  TIMEOUT 300)

add_subdirectory(ur5e)
add_subdirectory(phantom10a)
