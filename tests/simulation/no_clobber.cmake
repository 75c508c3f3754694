cmake_minimum_required(VERSION 3.13)
# A failed run never overwrites an earlier run's results: a good run writes
# results/, then a run that does not converge (exit status 4) and a run with
# bad input (exit status 1), both aimed at the same folder, must leave
# results/ as it was; the failed run's last converged state is in
# results.partial/.
file(REMOVE_RECURSE no_clobber)
file(MAKE_DIRECTORY no_clobber)

function(run prm expected_status)
  execute_process(COMMAND ${EXECUTABLE} ${SOURCE_DIR}/${prm}
    WORKING_DIRECTORY no_clobber
    OUTPUT_VARIABLE _out ERROR_VARIABLE _err RESULT_VARIABLE _status)
  if(NOT _status EQUAL ${expected_status})
    message(FATAL_ERROR "${prm}: exit status ${_status}, expected ${expected_status}:\n${_out}${_err}")
  endif()
endfunction()

run(patch_tet_2d.prm 0)
if(NOT EXISTS no_clobber/results/statistics.csv)
  message(FATAL_ERROR "the good run wrote no results/statistics.csv")
endif()
file(READ no_clobber/results/statistics.csv _before)
if(EXISTS no_clobber/results.partial)
  message(FATAL_ERROR "a successful run left results.partial behind")
endif()

run(nonconvergence.prm 4)
run(bad_boundary_id.prm 1)

file(READ no_clobber/results/statistics.csv _after)
if(NOT _before STREQUAL _after)
  message(FATAL_ERROR "a failed run changed results/statistics.csv")
endif()
if(NOT EXISTS no_clobber/results.partial/statistics.csv)
  message(FATAL_ERROR "the failed run left no results.partial/statistics.csv")
endif()
message(STATUS "results/ survived a failed run and a run with bad input")
