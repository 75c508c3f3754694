add_command_tests()

label_tests()
