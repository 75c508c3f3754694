# Command-line tests of the simulation program: patch tests, closed-form
# bar tests, serial against two MPI ranks, KINSOL against our Newton, the
# collapsed and scattered cubes, and every bad-input case.
add_command_tests()

# A failed run must leave an earlier run's results untouched.
add_test(NAME simulation/no_clobber
  COMMAND ${CMAKE_COMMAND}
    -DEXECUTABLE=$<TARGET_FILE:invertible-elasticity>
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/no_clobber.cmake
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

label_tests()
