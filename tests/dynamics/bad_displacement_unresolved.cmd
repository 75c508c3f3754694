@SOURCE_DIR@/bad_displacement_unresolved.prm
