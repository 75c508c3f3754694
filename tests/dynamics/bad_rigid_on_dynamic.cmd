@SOURCE_DIR@/bad_rigid_on_dynamic.prm
