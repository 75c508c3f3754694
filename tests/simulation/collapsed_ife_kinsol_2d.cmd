@SOURCE_DIR@/collapsed_ife_kinsol_2d.prm
