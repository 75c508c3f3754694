@SOURCE_DIR@/bar_uniaxial_3d.prm
