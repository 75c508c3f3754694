@SOURCE_DIR@/bad_maximum_barrier_stiffness.prm
