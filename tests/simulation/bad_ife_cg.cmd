@SOURCE_DIR@/bad_ife_cg.prm
