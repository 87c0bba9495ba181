add_subdirectory(shared)
add_subdirectory(firmware)
add_subdirectory(boards)
