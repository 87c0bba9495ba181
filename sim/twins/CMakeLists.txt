# Double-precision twins of the firmware's virtual tools, one folder per tool (DESIGN §3: every
# fixed-point kernel has one): references for the unit tests and the sim board's checks.
haptos_add_present_subdirectories(torus shift dumbbell coupling phantom)
