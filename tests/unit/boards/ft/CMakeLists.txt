# Tests of boards/ft: RDT record codec, status mapping, the driver state machine, the shared
# running-mean tare, the OptoForce codec and serial stream framer, the Net F/T client against a
# local UDP stand-in.
haptos_test(ft_unit_tests
  SOURCES rdt_record_test.cpp ft_driver_test.cpp running_tare_test.cpp
  DEPS haptos_ft
  LABELS unit)
haptos_test(ft_optoforce_tests SOURCES optoforce_test.cpp optoforce_stream_test.cpp DEPS haptos_ft_optoforce LABELS unit)
if(TARGET haptos_ft_netft)
  haptos_test(ft_netft_tests SOURCES netft_client_test.cpp DEPS haptos_ft_netft LABELS unit)
endif()
