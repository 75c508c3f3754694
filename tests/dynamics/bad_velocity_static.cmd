@SOURCE_DIR@/bad_velocity_static.prm
