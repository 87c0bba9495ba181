# Trident TRC004/TRC006 PUMA interface: register map, PUMA conversions, the TrcBoard and its spec
# parser (firmware side: haptos_trc_core), and the /dev/port, /dev/mem and sim-link backends plus
# the factory haptos-fw uses (POSIX: haptos_trc).
haptos_firmware_library(haptos_trc_core
  SOURCES src/conversions.cpp src/access.cpp src/trc_board.cpp src/spec.cpp
  DEPS haptos::shared haptos_ft haptos_board_api)
target_include_directories(haptos_trc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  haptos_host_library(haptos_trc
    SOURCES src/dev_port_backend.cpp src/dev_mem_backend.cpp src/sim_link_backend.cpp
            src/factory.cpp
    DEPS haptos_trc_core haptos_sim_link)
endif()
