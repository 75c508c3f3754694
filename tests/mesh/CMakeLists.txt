add_command_tests()
