@SOURCE_DIR@/bad_time_step.prm
