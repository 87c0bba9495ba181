# Device emulator tests, mirroring sim/devices/.
haptos_add_present_subdirectories(trc ati rtde optoforce)
