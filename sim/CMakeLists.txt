# The sim board: plant dynamics in double precision, device emulators, operator models (DESIGN §5).
add_subdirectory(model)
haptos_add_present_subdirectories(plant operator devices twins scenario simboard)
