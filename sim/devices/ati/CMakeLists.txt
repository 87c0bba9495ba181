# haptos_sim_ati: the ATI F/T transducer at the PUMA handle — true wrench in the sensing frame, bias,
# drift, noise, saturation, injected spikes — as Net F/T RDT records through boards/ft's encoder
# (README.md). Host side.
haptos_host_library(haptos_sim_ati
  SOURCES src/ati_sensor.cpp
  DEPS haptos_model haptos_ft)
target_include_directories(haptos_sim_ati PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
