@SOURCE_DIR@/bad_poissons_ratio_negative.prm
