@SOURCE_DIR@/bad_probe_nan.prm
