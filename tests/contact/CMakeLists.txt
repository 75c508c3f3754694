# Tests of contact with rigid obstacles (issue 19): the refusals as command
# tests, and the checks of check.py against answers known in advance.
add_command_tests()

check_tests(PREFIX check_ DATA ${CMAKE_CURRENT_SOURCE_DIR}
  CHECKS resting thin_plate bounce restart indent adaptive incline squeeze
         inexact gear scenes sweep spin inside between
  PARALLEL resting indent scenes sweep inside between)

label_tests()
