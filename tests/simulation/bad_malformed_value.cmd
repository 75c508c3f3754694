@SOURCE_DIR@/bad_malformed_value.prm
