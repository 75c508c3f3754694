@SOURCE_DIR@/bad_boundary_id.prm
