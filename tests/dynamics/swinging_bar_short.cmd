@SOURCE_DIR@/swinging_bar_short.prm
