@SOURCE_DIR@/patch_tet_2d.prm
