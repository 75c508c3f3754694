@SOURCE_DIR@/bad_unknown_entry.prm
