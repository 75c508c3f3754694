@SOURCE_DIR@/bad_unused_size_2d.prm
