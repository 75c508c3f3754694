@SOURCE_DIR@/amg_plain_aggregation.prm
