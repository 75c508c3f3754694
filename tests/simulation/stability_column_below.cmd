@SOURCE_DIR@/stability_column_below.prm
