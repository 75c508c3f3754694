@SOURCE_DIR@/bad_obstacle_scale.prm
