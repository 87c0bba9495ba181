# The UR5e over RTDE (README.md): the protocol codec and IEEE-754 conversions (firmware rules,
# portable: also built for Cortex-M4F by tests/unit/boards/ur5e), and on Linux the TCP client and
# Ur5eBoard with the URScript program it can upload (urscript/haptos_torque.script).
haptos_firmware_library(haptos_ur5e_rtde
  SOURCES src/ieee754.cpp src/rtde_types.cpp src/rtde_encode.cpp src/rtde_decode.cpp
  DEPS haptos::shared)
target_include_directories(haptos_ur5e_rtde PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  # The shipped program, embedded byte for byte so the upload sends exactly the file.
  set(_script ${CMAKE_CURRENT_SOURCE_DIR}/urscript/haptos_torque.script)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_script})
  file(READ ${_script} HAPTOS_URSCRIPT_TEXT)
  set(_gen ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
  configure_file(include/haptos/boards/ur5e/urscript_text.hpp.in
    ${_gen}/haptos/boards/ur5e/urscript_text.hpp @ONLY)
  haptos_firmware_library(haptos_ur5e
    SOURCES src/rtde_client.cpp src/ur5e_board.cpp src/ur5e_setup.cpp src/opto_link.cpp
            src/opto_serial.cpp
    DEPS haptos_ur5e_rtde haptos_board_api haptos_sim_link haptos_ft_optoforce haptos_robot)
  target_include_directories(haptos_ur5e PUBLIC ${_gen})
endif()
