@SOURCE_DIR@/bad_ife_newton.prm
