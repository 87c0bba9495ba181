# The OptoForce HEX-E emulator against boards/ft's driver (label unit): frames, rate, tare, and the
# round trip hand wrench -> counts -> compensated wrench at several orientations.
haptos_test(sim_optoforce_test
  SOURCES optoforce_sensor_test.cpp
  DEPS haptos_sim_optoforce
  LABELS unit)
