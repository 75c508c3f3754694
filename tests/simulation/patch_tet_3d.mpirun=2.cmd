@SOURCE_DIR@/patch_tet_3d.prm
