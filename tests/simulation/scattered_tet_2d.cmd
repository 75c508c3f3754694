@SOURCE_DIR@/scattered_tet_2d.prm
