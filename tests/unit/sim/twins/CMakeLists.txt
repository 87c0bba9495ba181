# The firmware's virtual tools against their double twins.
haptos_add_present_subdirectories(torus shift dumbbell coupling phantom)
