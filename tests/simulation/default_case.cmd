@SOURCE_DIR@/../../parameter_files/default.prm
