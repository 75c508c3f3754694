deal_ii_pickup_tests()

program_tests()
label_tests()
