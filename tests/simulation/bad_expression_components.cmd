@SOURCE_DIR@/bad_expression_components.prm
