@SOURCE_DIR@/bad_motion_not_finite.prm
