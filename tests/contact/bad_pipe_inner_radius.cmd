@SOURCE_DIR@/bad_pipe_inner_radius.prm
