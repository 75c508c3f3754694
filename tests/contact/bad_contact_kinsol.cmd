@SOURCE_DIR@/bad_contact_kinsol.prm
