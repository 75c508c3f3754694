@SOURCE_DIR@/bad_unknown_variable.prm
