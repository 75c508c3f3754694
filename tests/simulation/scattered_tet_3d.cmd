@SOURCE_DIR@/scattered_tet_3d.prm
