@SOURCE_DIR@/bad_broken_mesh.prm
