cmake_minimum_required(VERSION 3.13)
# A failed run never overwrites an earlier run's results: a good run writes
# results/ (statistics.csv with the documented columns, the .pvd series
# naming its .pvtu files, one .vtu per rank), then a run that does not converge (exit status 4) and a run with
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

run(scattered_hex_3d.prm 0)
foreach(_file statistics.csv solution.pvd solution_0000.pvtu solution_0000.0.vtu
    solution_0001.pvtu solution_0001.0.vtu)
  if(NOT EXISTS no_clobber/results/${_file})
    message(FATAL_ERROR "the good run wrote no results/${_file}")
  endif()
endforeach()
file(STRINGS no_clobber/results/statistics.csv _header LIMIT_COUNT 1)
if(NOT _header STREQUAL "step,time,dt,newton_iterations,linear_iterations,elastic_energy,kinetic_energy,external_work,damping_dissipation,energy_balance_error,ida_order,inverted_cells,inverted_at_vertices,min_J,wall_seconds")
  message(FATAL_ERROR "unexpected statistics.csv header: ${_header}")
endif()
file(READ no_clobber/results/solution.pvd _pvd)
if(NOT _pvd MATCHES "file=\"solution_0001.pvtu\"")
  message(FATAL_ERROR "solution.pvd does not list solution_0001.pvtu:\n${_pvd}")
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
