@SOURCE_DIR@/scattered_hex_3d.prm
