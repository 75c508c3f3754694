@SOURCE_DIR@/bad_damping_negative.prm
