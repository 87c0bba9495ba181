# Board tests, mirroring boards/.
haptos_add_present_subdirectories(trc ft linux sim-link phantom ur5e)
