@SOURCE_DIR@/scattered_hex_3d_steel.prm
