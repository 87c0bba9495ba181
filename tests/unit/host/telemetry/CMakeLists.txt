# Tests of host/telemetry (label unit): .htrec write/read round trip, the temp-file rule, byte
# offsets of damaged files, CSV headers with units, and the tools' one-line errors.
haptos_test(telemetry_recording_test
  SOURCES recording_test.cpp csv_export_test.cpp
  DEPS haptos_recording haptos_telemetry_csv
  LABELS unit)

haptos_test(telemetry_record_tool_test
  SOURCES record_tool_test.cpp
  DEPS haptos_recording haptos_sim_link
  LABELS unit
  TIMEOUT 60)
target_compile_definitions(telemetry_record_tool_test PRIVATE
  HAPTOS_RECORD_PATH="$<TARGET_FILE:haptos-record>")
add_dependencies(telemetry_record_tool_test haptos-record)

set(_export $<TARGET_FILE:haptos-export>)
set(_record $<TARGET_FILE:haptos-record>)
function(_telemetry_cli_test name status stderr_regex)
  haptos_script_test(cli.telemetry.${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_STATUS=${status} "-DEXPECT_STDERR=${stderr_regex}"
            -P ${PROJECT_SOURCE_DIR}/host/cli/check_cli.cmake -- ${ARGN}
    LABELS unit)
endfunction()
_telemetry_cli_test(export_not_a_recording 1 "haptos-export: .*README.md: not a haptos recording \\(bad magic at byte 0\\)"
                    ${_export} ${PROJECT_SOURCE_DIR}/host/telemetry/README.md --kind telemetry)
_telemetry_cli_test(export_missing_file 1 "haptos-export: .*nope.htrec: cannot open" ${_export} nope.htrec --kind event)
_telemetry_cli_test(export_unknown_kind 2 "--kind: unknown kind 'frames' \\(known: telemetry, event" ${_export} x.htrec --kind frames)
_telemetry_cli_test(export_needs_kind_or_dir 2 "give --kind K" ${_export} x.htrec)
_telemetry_cli_test(record_bad_url 2 "haptos-record: --listen: expected udp://HOST:PORT" ${_record} --listen 127.0.0.1:5 --out x.htrec)
_telemetry_cli_test(record_needs_out 2 "haptos-record: --out is required" ${_record} --listen udp://127.0.0.1:0)
