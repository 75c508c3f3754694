deal_ii_pickup_tests()

label_tests()
