# Tests of firmware/safety (label unit). The supervisor's fault scenarios through servo_step are in
# tests/unit/firmware/runtime and tests/unit/firmware/app (the PUMA model); these cover what needs
# no runtime: the supervisor's own checks and the singularity measures, time-stepped.
haptos_test(safety_supervisor_test
  SOURCES supervisor_test.cpp singularity_test.cpp
  DEPS haptos_safety
  LABELS unit)
