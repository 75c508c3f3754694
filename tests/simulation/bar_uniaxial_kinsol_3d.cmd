@SOURCE_DIR@/bar_uniaxial_kinsol_3d.prm
