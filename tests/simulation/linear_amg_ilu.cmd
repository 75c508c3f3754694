@SOURCE_DIR@/linear_amg_ilu.prm
