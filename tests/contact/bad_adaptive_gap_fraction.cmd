@SOURCE_DIR@/bad_adaptive_gap_fraction.prm
