@SOURCE_DIR@/bimaterial_gmsh_2d.prm
