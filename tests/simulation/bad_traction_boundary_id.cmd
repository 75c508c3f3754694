@SOURCE_DIR@/bad_traction_boundary_id.prm
