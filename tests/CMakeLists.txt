# The test suite in deal.II's style: every tests/<area>/<name>.cc (or .prm)
# with a <name>.output is picked up by DEAL_II_PICKUP_TESTS, built on demand
# and its "output" compared with numdiff. Command-line tests of the
# executable (tests/<area>/<name>.cmd) run through run_command_test.cmake.
set(TEST_LIBRARIES invertible-elasticity-lib Eigen3::Eigen)
set(TEST_TARGET invertible-elasticity)
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

find_program(NUMDIFF_EXECUTABLE NAMES numdiff)
if(NOT NUMDIFF_EXECUTABLE)
  message(FATAL_ERROR "numdiff is needed by the tests: apt-get install numdiff")
endif()

# add_command_tests(): one test per <name>.cmd in the current folder. The
# .cmd file holds the command-line arguments (@SOURCE_DIR@ stands for the
# folder); <name>.stdin, if present, is the standard input; <name>.output
# holds the expected stdout, stderr and exit status; <name>.numdiff, if
# present, holds numdiff's tolerance options instead of the defaults. A name
# ending in .mpirun=N (deal.II's convention) runs under mpiexec with N ranks.
function(add_command_tests)
  get_filename_component(_category ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  file(GLOB _commands ${CMAKE_CURRENT_SOURCE_DIR}/*.cmd)
  foreach(_cmd ${_commands})
    get_filename_component(_file ${_cmd} NAME)
    string(REGEX REPLACE "\\.cmd$" "" _name ${_file})
    set(_ranks 0)
    if(_name MATCHES "\\.mpirun=([0-9]+)$")
      set(_ranks ${CMAKE_MATCH_1})
    endif()
    set(_stdin ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.stdin)
    if(NOT EXISTS ${_stdin})
      set(_stdin /dev/null)
    endif()
    set(_numdiff_options "-a;1e-6;-r;1e-8")
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.numdiff)
      file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.numdiff _numdiff_options)
      string(STRIP "${_numdiff_options}" _numdiff_options)
      separate_arguments(_numdiff_options UNIX_COMMAND "${_numdiff_options}")
    endif()
    string(REPLACE ";" "," _numdiff_options "${_numdiff_options}")
    set(_dir ${CMAKE_CURRENT_BINARY_DIR}/${_name})
    file(MAKE_DIRECTORY ${_dir})
    add_test(NAME ${_category}/${_name}
      COMMAND ${CMAKE_COMMAND}
        -DEXECUTABLE=$<TARGET_FILE:invertible-elasticity>
        -DCOMMAND_FILE=${_cmd}
        -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
        -DSTDIN=${_stdin}
        -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/${_name}.output
        -DNUMDIFF=${NUMDIFF_EXECUTABLE}
        "-DNUMDIFF_OPTIONS=${_numdiff_options}"
        -DRANKS=${_ranks}
        -DMPIEXEC=${DEAL_II_MPIEXEC}
        -P ${CMAKE_SOURCE_DIR}/tests/run_command_test.cmake
      WORKING_DIRECTORY ${_dir})
    set_tests_properties(${_category}/${_name} PROPERTIES LABELS ${_category} TIMEOUT 600)
    if(_ranks GREATER 0)
      set_tests_properties(${_category}/${_name} PROPERTIES PROCESSORS ${_ranks})
    endif()
  endforeach()
endfunction()

# label_tests(): every test of the current folder gets the label of its
# name's first part (kinematics/signed_svd.release -> kinematics), unless it
# has labels already, and the label "quick" if quick.txt lists it. Called at
# the end of every folder's CMakeLists.txt (set_tests_properties only sees
# the tests of its own folder).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/quick.txt _quick_tests REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/quick.txt)
# check_tests(PREFIX <prefix> DATA <folder> CHECKS <name>... [PARALLEL
# <name>...]): one test <category>/<prefix><name> per check of the current
# folder's check.py, run as `check.py EXE DATA NAME` in a folder of its own
# under the binary folder, with a timeout of 10 minutes; the checks named in
# PARALLEL run on 2 ranks and hold 2 processors. The one registration of
# the check scripts (contact, dynamics, experiments).
function(check_tests)
  cmake_parse_arguments(_c "" "PREFIX;DATA" "CHECKS;PARALLEL" ${ARGN})
  get_filename_component(_category ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  find_program(PYTHON3_EXECUTABLE NAMES python3 HINTS /usr/bin)
  foreach(_check ${_c_CHECKS})
    set(_name ${_category}/${_c_PREFIX}${_check})
    set(_dir ${CMAKE_CURRENT_BINARY_DIR}/check_${_check})
    file(MAKE_DIRECTORY ${_dir})
    add_test(NAME ${_name}
      COMMAND ${PYTHON3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check.py
        $<TARGET_FILE:invertible-elasticity> ${_c_DATA} ${_check}
      WORKING_DIRECTORY ${_dir})
    set_tests_properties(${_name} PROPERTIES TIMEOUT 600)
    if(_check IN_LIST _c_PARALLEL)
      set_tests_properties(${_name} PROPERTIES PROCESSORS 2)
    endif()
  endforeach()
endfunction()

function(label_tests)
  get_property(_tests DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} PROPERTY TESTS)
  foreach(_test ${_tests})
    get_test_property(${_test} LABELS _labels)
    if(NOT _labels)
      string(REGEX REPLACE "/.*$" "" _labels ${_test})
    endif()
    if(_test IN_LIST _quick_tests)
      list(APPEND _labels quick)
    endif()
    set_tests_properties(${_test} PROPERTIES LABELS "${_labels}")
  endforeach()
endfunction()

# program_tests(): the C++ tests of the current folder (deal_ii_pickup_tests)
# must not race. deal.II 9.4 builds a test's executable inside the test
# (run_test.cmake builds its diff target), and NAME.output and
# NAME.mpirun=2.output are two tests of one executable: under ctest -j2 both
# linked it at once ("file is empty"). So every test of a C++ program
# requires the fixture tests/build_programs, which builds all of them before
# any runs, and the variants of one program hold a lock of its name, so that
# they never run (nor check their build) at the same time.
function(program_tests)
  get_property(_tests DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} PROPERTY TESTS)
  foreach(_test ${_tests})
    if(_test MATCHES "^([^/]+)/([^.]+)(\\.mpirun=[0-9]+)?\\.([a-z]+)$")
      set(_program ${CMAKE_MATCH_1}.${CMAKE_MATCH_2}.${CMAKE_MATCH_4})
      if(TARGET ${_program})
        set_property(GLOBAL APPEND PROPERTY TEST_PROGRAMS ${_program})
        set_tests_properties(${_test} PROPERTIES
          FIXTURES_REQUIRED test_programs RESOURCE_LOCK ${_program})
      endif()
    endif()
  endforeach()
endfunction()

add_subdirectory(kinematics)
add_subdirectory(material)
add_subdirectory(driver)
add_subdirectory(contour)
add_subdirectory(mesh)
add_subdirectory(simulation)
add_subdirectory(dynamics)
add_subdirectory(contact)
add_subdirectory(self_contact)
add_subdirectory(solver)
add_subdirectory(unit)
add_subdirectory(hostile)
add_subdirectory(experiments)
add_subdirectory(scripts)

# The fixture of program_tests(): one build of every C++ test program, on
# all cores, before the first of them runs.
get_property(_programs GLOBAL PROPERTY TEST_PROGRAMS)
list(REMOVE_DUPLICATES _programs)
include(ProcessorCount)
ProcessorCount(_cores)
if(_cores LESS 1)
  set(_cores 1)
endif()
add_test(NAME tests/build_programs
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} -j ${_cores}
    --target ${_programs})
set_tests_properties(tests/build_programs PROPERTIES
  FIXTURES_SETUP test_programs LABELS build TIMEOUT 1800
  PROCESSORS ${_cores})

# Formatting: every C++ file must be as clang-format (with .clang-format)
# leaves it.
find_program(CLANG_FORMAT_EXECUTABLE NAMES clang-format-14 clang-format)
if(CLANG_FORMAT_EXECUTABLE)
  file(GLOB_RECURSE _cxx_files CONFIGURE_DEPENDS
    ${CMAKE_SOURCE_DIR}/include/*.h ${CMAKE_SOURCE_DIR}/source/*.cc
    ${CMAKE_SOURCE_DIR}/tests/*.h ${CMAKE_SOURCE_DIR}/tests/*.cc
    ${CMAKE_SOURCE_DIR}/benchmarks/*.cc)
  add_test(NAME style/clang_format
    COMMAND ${CLANG_FORMAT_EXECUTABLE} --dry-run -Werror ${_cxx_files}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
else()
  message(WARNING "clang-format not found: the formatting test is not run")
endif()

# The include rule of doc/architecture.md: each folder includes only its own
# and lower layers.
add_test(NAME style/layering
  COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/check_layering.py ${CMAKE_SOURCE_DIR})

label_tests()
