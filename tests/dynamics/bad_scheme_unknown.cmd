@SOURCE_DIR@/bad_scheme_unknown.prm
