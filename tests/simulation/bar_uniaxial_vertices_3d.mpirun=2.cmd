@SOURCE_DIR@/bar_uniaxial_vertices_3d.mpirun=2.prm
