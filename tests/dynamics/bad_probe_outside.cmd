@SOURCE_DIR@/bad_probe_outside.prm
