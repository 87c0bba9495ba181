# Device emulators of the sim board, one folder per device (DESIGN §5).
haptos_add_present_subdirectories(trc ati rtde optoforce phantom)
