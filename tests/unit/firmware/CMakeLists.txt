# Unit tests of firmware/ (mirrors its tree); they also run on aarch64 through qemu-aarch64.
add_subdirectory(selftest)
add_subdirectory(robot)
add_subdirectory(safety)
add_subdirectory(runtime)
haptos_add_present_subdirectories(tools app)
