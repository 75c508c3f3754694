@SOURCE_DIR@/free_fall.prm
