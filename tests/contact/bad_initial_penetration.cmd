@SOURCE_DIR@/bad_initial_penetration.prm
