# Tests of contact with rigid obstacles (issue 19): the refusals as command
# tests, and the checks of check.py against answers known in advance.
add_command_tests()

find_program(PYTHON3_EXECUTABLE NAMES python3 HINTS /usr/bin)
foreach(_check resting thin_plate bounce restart indent adaptive incline squeeze inexact gear scenes sweep spin inside between)
  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/check_${_check})
  file(MAKE_DIRECTORY ${_dir})
  add_test(NAME contact/check_${_check}
    COMMAND ${PYTHON3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check.py
      $<TARGET_FILE:invertible-elasticity> ${CMAKE_CURRENT_SOURCE_DIR} ${_check}
    WORKING_DIRECTORY ${_dir})
  set_tests_properties(contact/check_${_check} PROPERTIES TIMEOUT 600)
  if(_check STREQUAL "resting" OR _check STREQUAL "indent" OR
     _check STREQUAL "scenes" OR _check STREQUAL "sweep" OR
     _check STREQUAL "inside" OR _check STREQUAL "between")
    set_tests_properties(contact/check_${_check} PROPERTIES PROCESSORS 2)
  endif()
endforeach()

label_tests()
