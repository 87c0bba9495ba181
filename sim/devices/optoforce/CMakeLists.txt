# haptos_sim_optoforce: the OptoForce HEX-E at the UR5e's handle — the hand's wrench in the sensing
# frame plus the weight of the sensor's tool side and the handle, offset, drift, noise, int16 counts
# and overload bits — as General DAQ frames through boards/ft's encoder, and the DAQ's serial port
# as a pseudo-terminal (opto_pty.hpp). Host side.
haptos_host_library(haptos_sim_optoforce
  SOURCES src/optoforce_sensor.cpp src/opto_pty.cpp
  DEPS haptos_model haptos_ft_optoforce)
target_include_directories(haptos_sim_optoforce PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
