deal_ii_pickup_tests()
add_command_tests()
