@SOURCE_DIR@/momentum_free_body_tet_3d.prm
