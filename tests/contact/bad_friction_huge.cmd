@SOURCE_DIR@/bad_friction_huge.prm
