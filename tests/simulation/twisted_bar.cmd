@SOURCE_DIR@/../../parameter_files/twisted_bar.prm
