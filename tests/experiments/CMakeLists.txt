# Outcome checks of the paper's experiments (check.py): each runs a file of
# parameter_files/experiments/ and checks the paper's claim.
find_program(PYTHON3_EXECUTABLE NAMES python3 HINTS /usr/bin)
foreach(_check fig1 fig2 fig3 fig6 fig7 study collapse_3d)
  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/check_${_check})
  file(MAKE_DIRECTORY ${_dir})
  add_test(NAME experiments/${_check}
    COMMAND ${PYTHON3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check.py
      $<TARGET_FILE:invertible-elasticity>
      ${CMAKE_SOURCE_DIR}/parameter_files/experiments ${_check}
    WORKING_DIRECTORY ${_dir})
  set_tests_properties(experiments/${_check} PROPERTIES LABELS experiments TIMEOUT 600)
endforeach()

label_tests()
