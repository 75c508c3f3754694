@SOURCE_DIR@/bad_velocity_expression.prm
