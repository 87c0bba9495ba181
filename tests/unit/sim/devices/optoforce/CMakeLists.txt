# The OptoForce HEX-E emulator against boards/ft's driver (label unit): frames, rate, tare, and the
# round trip hand wrench -> counts -> compensated wrench at several orientations.
haptos_test(sim_optoforce_test
  SOURCES optoforce_sensor_test.cpp
  DEPS haptos_sim_optoforce
  LABELS unit)

# The serial path end to end (label unit): boards/ur5e's serial OptoForce transport against the
# emulator on a pseudo-terminal, and its one-line errors.
if(TARGET haptos_ur5e)
  haptos_test(sim_optoforce_serial_test
    SOURCES opto_serial_test.cpp
    DEPS haptos_sim_optoforce haptos_ur5e
    LABELS unit)
endif()
