@SOURCE_DIR@/drift_unresolved_ida.prm
