@SOURCE_DIR@/bad_unused_size.prm
