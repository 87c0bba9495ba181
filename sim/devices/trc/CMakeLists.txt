# The TRC004 register emulator and the sim board's end of the TRC sim link (UDP).
haptos_host_library(haptos_sim_trc
  SOURCES src/trc004_emulator.cpp src/sim_link_server.cpp
  DEPS haptos_trc_core haptos_sim_link)
target_include_directories(haptos_sim_trc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
