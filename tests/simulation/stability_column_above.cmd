@SOURCE_DIR@/stability_column_above.prm
