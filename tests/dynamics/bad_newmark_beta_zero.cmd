@SOURCE_DIR@/bad_newmark_beta_zero.prm
