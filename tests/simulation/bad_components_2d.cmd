@SOURCE_DIR@/bad_components_2d.prm
