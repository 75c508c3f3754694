@SOURCE_DIR@/bad_missing_mesh.prm
