@SOURCE_DIR@/../../parameter_files/scattered_recovery.prm
