@SOURCE_DIR@/bad_contact_ida.prm
