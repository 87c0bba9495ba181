# The control image: no heap, no exceptions, no RTTI, fixed point only (DESIGN §3).
add_subdirectory(selftest)
add_subdirectory(robot)
add_subdirectory(safety)
add_subdirectory(runtime)
haptos_add_present_subdirectories(tools app)
