# The scripts of scripts/ (label "scripts"): --help, command lines, a
# relative BUILD_DIR, output paths with '#' and spaces (check_scripts.py).
find_program(PYTHON3_EXECUTABLE NAMES python3 HINTS /usr/bin)
foreach(_check help options study figure1 figure3 scene)
  add_test(NAME scripts/${_check}
    COMMAND ${PYTHON3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_scripts.py
      $<TARGET_FILE_DIR:invertible-elasticity> ${_check}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(scripts/${_check} PROPERTIES LABELS scripts TIMEOUT 300)
endforeach()

label_tests()
