@SOURCE_DIR@/linear_auto_limit.prm
