@SOURCE_DIR@/bad_simplex_quadrature.prm
