@SOURCE_DIR@/bad_contact_ife.prm
