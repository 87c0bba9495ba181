# Tests of boards/sim-link (label unit): udp:// parsing and its one-line errors, UDP send/receive
# with timeouts on the loopback, frames over it, and the generic sim-link board's protocol.
haptos_test(sim_link_test
  SOURCES udp_url_test.cpp udp_socket_test.cpp sim_link_board_test.cpp
  DEPS haptos_sim_link
  LABELS unit)
