@SOURCE_DIR@/nonconvergence.prm
