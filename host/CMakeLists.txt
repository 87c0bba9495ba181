# Host programs: generators, CLIs, visualizer (DESIGN §7).
add_subdirectory(tools)
add_subdirectory(cli)
add_subdirectory(viz)
haptos_add_present_subdirectories(telemetry)
