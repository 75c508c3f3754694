@SOURCE_DIR@/patch_hex_2d.prm
