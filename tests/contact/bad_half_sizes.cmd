@SOURCE_DIR@/bad_half_sizes.prm
