@SOURCE_DIR@/linear_amg_sgs.prm
