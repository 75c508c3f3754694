@SOURCE_DIR@/bad_poissons_ratio_half.prm
