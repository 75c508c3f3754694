@SOURCE_DIR@/bad_duplicate_material_id.prm
