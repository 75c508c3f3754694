@SOURCE_DIR@/bad_expression.prm
