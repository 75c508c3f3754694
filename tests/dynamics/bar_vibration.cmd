@SOURCE_DIR@/bar_vibration.prm
