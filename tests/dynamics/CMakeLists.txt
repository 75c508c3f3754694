# Tests of the dynamic schemes: command tests (standard output and exit
# status) and the checks of check.py, which read probes.csv and
# statistics.csv of their runs.
add_command_tests()

check_tests(PREFIX check_ DATA ${CMAKE_CURRENT_SOURCE_DIR}
  CHECKS free_fall free_fall_2d free_fall_3d time_axis bar_period energy
         parallel restart rest_shape second_order
  PARALLEL free_fall_2d parallel restart second_order)

label_tests()
