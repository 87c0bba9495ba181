# The virtual tools beyond idle (DESIGN §6), one file per tool, each a ToolEntry for the runtime's
# static tool table: gravity (weightless handle) and wall (unilateral spring-damper).
haptos_firmware_library(haptos_tools
  SOURCES
    src/gravity_tool.cpp
    src/wall_tool.cpp
  DEPS haptos_runtime haptos_robot haptos::shared)
target_include_directories(haptos_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# One folder per tool beyond gravity and wall: the PUMA torus and shift pattern, the dumbbell, the
# UR5e coupling, the PHANToM tools.
haptos_add_present_subdirectories(torus shift dumbbell coupling phantom)
