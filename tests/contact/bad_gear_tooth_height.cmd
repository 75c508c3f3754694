@SOURCE_DIR@/bad_gear_tooth_height.prm
