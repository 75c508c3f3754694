# Tests of the dynamic schemes: command tests (standard output and exit
# status) and the checks of check.py, which read probes.csv and
# statistics.csv of their runs.
add_command_tests()

find_program(PYTHON3_EXECUTABLE NAMES python3 HINTS /usr/bin)
foreach(_check free_fall free_fall_2d free_fall_3d time_axis bar_period energy parallel restart rest_shape second_order)
  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/check_${_check})
  file(MAKE_DIRECTORY ${_dir})
  add_test(NAME dynamics/check_${_check}
    COMMAND ${PYTHON3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check.py
      $<TARGET_FILE:invertible-elasticity> ${CMAKE_CURRENT_SOURCE_DIR} ${_check}
    WORKING_DIRECTORY ${_dir})
  set_tests_properties(dynamics/check_${_check} PROPERTIES TIMEOUT 600)
  if(_check STREQUAL "parallel" OR _check STREQUAL "restart" OR
     _check STREQUAL "second_order")
    set_tests_properties(dynamics/check_${_check} PROPERTIES PROCESSORS 2)
  endif()
endforeach()

label_tests()
