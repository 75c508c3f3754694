# The hostile-input suite (label "hostile"): one test hostile/<name> per
# case of cases.py, run by run_case.py in a fresh folder under this binary
# folder. Each case checks the exit status, that standard error is exactly
# one 'invertible-elasticity: error: ...' line naming what is wrong (rank
# 0's on 2 ranks), that standard output shows no nan/inf, that files of the
# user's (an earlier results/, a results.old/) are untouched and that a
# failing run publishes nothing, and that the run does not hang.
#   ctest -j2 -L hostile
#   python3 tests/hostile/run_case.py --exe build/invertible-elasticity NAME|all
find_package(Python3 COMPONENTS Interpreter REQUIRED)
if(NOT DEAL_II_MPIEXEC)
  find_program(DEAL_II_MPIEXEC NAMES mpiexec mpirun)
endif()

execute_process(
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cases.py --list
  OUTPUT_VARIABLE _hostile_cases
  RESULT_VARIABLE _hostile_status)
if(NOT _hostile_status EQUAL 0)
  message(FATAL_ERROR "tests/hostile/cases.py --list failed")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/cases.py)

string(REPLACE "\n" ";" _hostile_cases "${_hostile_cases}")
foreach(_line ${_hostile_cases})
  if(NOT _line MATCHES "^([A-Za-z0-9_]+) ([0-9]+)$")
    continue()
  endif()
  set(_name ${CMAKE_MATCH_1})
  set(_processors ${CMAKE_MATCH_2})
  add_test(NAME hostile/${_name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_case.py
      --exe $<TARGET_FILE:invertible-elasticity>
      --mpiexec ${DEAL_II_MPIEXEC}
      --work ${CMAKE_CURRENT_BINARY_DIR}
      ${_name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # The cases' own timeouts (10 s for most) catch hangs; this one catches
  # the harness itself.
  set_tests_properties(hostile/${_name} PROPERTIES LABELS hostile TIMEOUT 90)
  if(_processors GREATER 1)
    set_tests_properties(hostile/${_name} PROPERTIES PROCESSORS ${_processors})
  endif()
endforeach()

label_tests()
