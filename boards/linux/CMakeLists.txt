# The firmware as a Linux process (README.md): the platform (clock, deadlines, real-time setup,
# stop signals) and haptos-fw, which runs firmware/app's cycle over the sim link or a TRC card.
haptos_host_library(haptos_linux_platform
  SOURCES src/platform.cpp
  DEPS haptos::shared)
target_include_directories(haptos_linux_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(HAPTOS_PLATFORM STREQUAL "host")
  find_package(CLI11 REQUIRED)
  find_package(tomlplusplus REQUIRED)
  haptos_host_library(haptos_fw_process
    SOURCES src/fw_options.cpp src/fw_config.cpp src/fw_process.cpp
    DEPS haptos_linux_platform haptos_app haptos_servo_config haptos_sim_link haptos_trc
         haptos_ur5e haptos_phantom_sim CLI11::CLI11 tomlplusplus::tomlplusplus)
  target_include_directories(haptos_fw_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  haptos_executable(haptos-fw SOURCES src/fw_main.cpp DEPS haptos_fw_process)
  # GCC 12 reports a potential null dereference inside CLI11's inlined string splitting (a false
  # positive in the library, not in our code).
  target_compile_options(haptos_fw_process PRIVATE -Wno-null-dereference)
  target_compile_options(haptos-fw PRIVATE -Wno-null-dereference)
endif()
