# Tests of sim/devices/ati: noise and drift statistics, saturation and status, frame transform,
# injections, determinism, and the RDT bytes through boards/ft's decoder.
haptos_test(ati_sensor_test SOURCES ati_sensor_test.cpp
  DEPS haptos_sim_ati haptos_ft haptos_model LABELS unit)
target_compile_definitions(ati_sensor_test PRIVATE
  HAPTOS_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../../../shared/models")
