add_subdirectory(model)
haptos_add_present_subdirectories(plant operator devices twins scenario simboard)
