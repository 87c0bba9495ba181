# One folder per device or target behind one narrow I/O interface (DESIGN §4).
if(HAPTOS_PLATFORM STREQUAL "mcu")
  add_subdirectory(${HAPTOS_BOARD})
else()
  haptos_add_present_subdirectories(common ft trc sim-link linux phantom ur5e)
endif()
