@SOURCE_DIR@/bad_damping_static.prm
