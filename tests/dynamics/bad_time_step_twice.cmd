@SOURCE_DIR@/bad_time_step_twice.prm
