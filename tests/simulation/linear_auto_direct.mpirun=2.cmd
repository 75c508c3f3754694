@SOURCE_DIR@/linear_auto_direct.prm
