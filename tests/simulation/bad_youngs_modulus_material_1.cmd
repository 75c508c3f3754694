@SOURCE_DIR@/bad_youngs_modulus_material_1.prm
