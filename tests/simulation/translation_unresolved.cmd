@SOURCE_DIR@/translation_unresolved.prm
