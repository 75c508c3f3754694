@SOURCE_DIR@/iteration_log.prm
