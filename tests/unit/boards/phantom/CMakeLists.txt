# Tests of boards/phantom: the drive tables against the drive file, the fixed-point conversions and
# thermal model against their double twins, and the PhantomBoard through MmioPort against the
# emulated card (sim/twins/phantom). The twin and the drive-file loader are host libraries (sim/ is
# built on the build machine only), hence these tests too.
if(TARGET haptos_twin_phantom)
  haptos_test(phantom_board_tests
    SOURCES conversions_test.cpp thermal_test.cpp phantom_board_test.cpp
    DEPS haptos_phantom_core haptos_twin_phantom haptos_model
    LABELS unit)
  target_compile_definitions(phantom_board_tests PRIVATE
    HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
endif()
# The sim-link port against the card served on the sim link (sim/devices/phantom), in-process.
if(TARGET haptos_sim_phantom AND TARGET haptos_phantom_sim)
  haptos_test(phantom_sim_link_tests
    SOURCES sim_link_port_test.cpp
    DEPS haptos_phantom_sim haptos_sim_phantom
    LABELS unit)
endif()
