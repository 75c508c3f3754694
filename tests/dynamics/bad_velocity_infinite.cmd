@SOURCE_DIR@/bad_velocity_infinite.prm
