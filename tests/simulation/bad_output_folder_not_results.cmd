@SOURCE_DIR@/bad_output_folder_not_results.prm
