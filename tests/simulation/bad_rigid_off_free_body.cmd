@SOURCE_DIR@/bad_rigid_off_free_body.prm
