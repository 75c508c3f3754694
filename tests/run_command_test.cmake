cmake_minimum_required(VERSION 3.13)
# Runs the executable with the arguments of COMMAND_FILE and standard input
# STDIN in the current directory, writes stdout, stderr and the exit status
# to "output" and compares it with EXPECTED by numdiff, with the tolerances
# of deal.II's run_test.sh.
file(READ ${COMMAND_FILE} _arguments)
string(STRIP "${_arguments}" _arguments)
string(REPLACE "@SOURCE_DIR@" "${SOURCE_DIR}" _arguments "${_arguments}")
separate_arguments(_arguments UNIX_COMMAND "${_arguments}")

# Mesh files beside the test are copied into the working folder, so that
# parameter files can name them by a relative path.
file(GLOB _meshes ${SOURCE_DIR}/*.msh ${SOURCE_DIR}/*.vtk ${SOURCE_DIR}/*.inp)
if(_meshes)
  file(COPY ${_meshes} DESTINATION .)
endif()

# RANKS > 0: run under mpiexec (as root Open MPI needs to be told it may).
set(_launcher)
if(RANKS GREATER 0)
  set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
  set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
  set(ENV{OMPI_MCA_rmaps_base_oversubscribe} 1)
  set(_launcher ${MPIEXEC} -n ${RANKS})
endif()

execute_process(COMMAND ${_launcher} ${EXECUTABLE} ${_arguments}
  INPUT_FILE ${STDIN}
  OUTPUT_VARIABLE _stdout
  ERROR_VARIABLE _stderr
  RESULT_VARIABLE _status)
# Timer tables (lines starting with '|' or '+') hold wall times, which a
# test never compares.
string(REGEX REPLACE "\n[|+][^\n]*" "" _stdout "${_stdout}")
string(REPLACE "${SOURCE_DIR}/" "" _stdout "${_stdout}")
string(REPLACE "${SOURCE_DIR}/" "" _stderr "${_stderr}")
file(WRITE output "stdout:\n${_stdout}stderr:\n${_stderr}exit status: ${_status}\n")

if(NOT NUMDIFF_OPTIONS)
  set(NUMDIFF_OPTIONS "-a,1e-6,-r,1e-8")
endif()
string(REPLACE "," ";" _numdiff_options "${NUMDIFF_OPTIONS}")
execute_process(COMMAND ${NUMDIFF} ${_numdiff_options} -s " \t\n=,:;<>[](){}^"
    ${EXPECTED} output
  OUTPUT_VARIABLE _diff
  RESULT_VARIABLE _diff_status)
if(NOT _diff_status EQUAL 0)
  message(FATAL_ERROR "output differs from ${EXPECTED}:\n${_diff}")
endif()
