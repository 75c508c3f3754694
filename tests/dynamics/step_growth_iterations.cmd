@SOURCE_DIR@/step_growth_iterations.prm
