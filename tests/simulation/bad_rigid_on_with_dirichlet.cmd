@SOURCE_DIR@/bad_rigid_on_with_dirichlet.prm
