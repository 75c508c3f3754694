@SOURCE_DIR@/traction_bar_3d.prm
