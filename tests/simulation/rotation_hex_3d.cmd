@SOURCE_DIR@/rotation_hex_3d.prm
