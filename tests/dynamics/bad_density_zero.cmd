@SOURCE_DIR@/bad_density_zero.prm
