# haptos-dumbbell-sweep (host): the smallest stable dumbbell mass and inertia of the admittance
# loop, the PUMA 560 twin plant around the firmware's dumbbell tool (dumbbell_sweep_main.cpp).
find_package(CLI11 REQUIRED)
haptos_executable(haptos-dumbbell-sweep
  SOURCES dumbbell_sweep_main.cpp dumbbell_sweep_run.cpp
  DEPS haptos_twin_dumbbell haptos_tool_dumbbell haptos_servo_config haptos_model CLI11::CLI11)
target_compile_definitions(haptos-dumbbell-sweep PRIVATE
  HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
