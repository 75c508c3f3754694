@SOURCE_DIR@/collapsed_hex_3d.prm
