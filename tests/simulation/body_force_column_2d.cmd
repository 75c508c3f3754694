@SOURCE_DIR@/body_force_column_2d.prm
