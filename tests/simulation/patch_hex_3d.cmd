@SOURCE_DIR@/patch_hex_3d.prm
