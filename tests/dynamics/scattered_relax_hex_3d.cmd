@SOURCE_DIR@/scattered_relax_hex_3d.prm
