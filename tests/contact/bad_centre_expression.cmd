@SOURCE_DIR@/bad_centre_expression.prm
