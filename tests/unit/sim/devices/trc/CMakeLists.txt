# Tests of the TRC004 emulator and the sim link: register semantics (trc.md §8), the driver <->
# emulator round trips, and the whole loop over real loopback UDP with a thread as the sim board.
haptos_test(sim_trc_tests
  SOURCES trc004_emulator_test.cpp driver_emulator_test.cpp sim_link_loop_test.cpp
  DEPS haptos_sim_trc haptos_trc
  LABELS unit)
