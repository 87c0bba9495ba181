# Tests mirror the tree they test: tests/unit/shared/fx tests shared/include/haptos/fx, and so on.
# Families (CTest labels): unit, hil, snapshot, cross, fuzz.
if(NOT HAPTOS_PLATFORM STREQUAL "mcu")
  add_subdirectory(unit)
endif()
add_subdirectory(cross)
if(HAPTOS_PLATFORM STREQUAL "host")
  add_subdirectory(fuzz)
  add_subdirectory(bench)
  # The host-asan preset runs only the unit and fuzz families (./haptos preset_labels); it skips
  # compiling the snapshot tests it would not run.
  if(HAPTOS_SNAPSHOT_TESTS)
    add_subdirectory(snapshot)
  endif()
  haptos_add_present_subdirectories(hil)
endif()
