deal_ii_pickup_tests()

# Open MPI refuses to run as root unless told it may (the tests run as root
# in containers), and may need more slots than cores.
get_property(_tests DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} PROPERTY TESTS)
foreach(_test ${_tests})
  if(_test MATCHES "\\.mpirun=")
    set_tests_properties(${_test} PROPERTIES ENVIRONMENT
      "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  endif()
endforeach()

program_tests()
label_tests()
