@SOURCE_DIR@/bad_boundary_ids.prm
