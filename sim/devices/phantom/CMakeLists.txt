# The PHANToM card's sim-link side: the register emulator of sim/twins/phantom served over the
# port-level link (the TRC link server's socket and frames; the card is another register window).
haptos_host_library(haptos_sim_phantom
  SOURCES src/phantom_link.cpp
  DEPS haptos_twin_phantom haptos_sim_trc)
target_include_directories(haptos_sim_phantom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
