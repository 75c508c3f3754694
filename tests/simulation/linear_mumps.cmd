@SOURCE_DIR@/linear_mumps.prm
