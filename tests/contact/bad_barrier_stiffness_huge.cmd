@SOURCE_DIR@/bad_barrier_stiffness_huge.prm
