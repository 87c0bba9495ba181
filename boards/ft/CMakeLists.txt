# ATI Net F/T: the RDT record and the driver state machine (firmware side), and the UDP client of
# a real sensor box (host side, Linux).
haptos_firmware_library(haptos_ft
  SOURCES src/rdt_record.cpp src/ft_driver.cpp
  DEPS haptos::shared)
target_include_directories(haptos_ft PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# OptoForce HEX-E (UR5e handle): General DAQ frames and their serial stream framer, counts -> SI,
# offset and gravity compensation.
haptos_firmware_library(haptos_ft_optoforce
  SOURCES src/optoforce.cpp src/optoforce_stream.cpp
  DEPS haptos::shared)
target_include_directories(haptos_ft_optoforce PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  haptos_host_library(haptos_ft_netft SOURCES src/netft_client.cpp DEPS haptos_ft)
endif()
