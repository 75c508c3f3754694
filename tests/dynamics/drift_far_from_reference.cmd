@SOURCE_DIR@/drift_far_from_reference.prm
