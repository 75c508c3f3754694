@SOURCE_DIR@/bad_axis_zero.prm
