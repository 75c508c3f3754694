# Google Benchmark programs, built by the normal build and never run by the
# tests. Results and the commands that produced them: doc/benchmarks.md.
add_executable(constitutive-benchmarks
  ${CMAKE_CURRENT_SOURCE_DIR}/svd.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/material_point.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/obstacle.cc)
target_link_libraries(constitutive-benchmarks benchmark::benchmark_main)

# Fixed call counts for callgrind (instruction_counts.sh).
add_executable(kernel-loop ${CMAKE_CURRENT_SOURCE_DIR}/kernel_loop.cc)

foreach(_target constitutive-benchmarks kernel-loop)
  deal_ii_setup_target(${_target})
  target_link_libraries(${_target} invertible-elasticity-lib Eigen3::Eigen)
  # The same optimisation as the library's kernels, so that the baselines
  # compete on equal terms.
  target_compile_options(${_target} PRIVATE "$<$<CONFIG:Release>:-O3>")
endforeach()

# The assembly per quadrature point against the kernel (its own main: MPI).
add_executable(assembly-benchmarks ${CMAKE_CURRENT_SOURCE_DIR}/assembly.cc)
deal_ii_setup_target(assembly-benchmarks)
target_link_libraries(assembly-benchmarks invertible-elasticity-lib
  benchmark::benchmark)
target_compile_options(assembly-benchmarks PRIVATE "$<$<CONFIG:Release>:-O3>")

# What a Newton iteration pays for self-contact (its own main: MPI).
add_executable(self-contact-benchmarks
  ${CMAKE_CURRENT_SOURCE_DIR}/self_contact.cc)
deal_ii_setup_target(self-contact-benchmarks)
target_link_libraries(self-contact-benchmarks invertible-elasticity-lib
  benchmark::benchmark)
target_compile_options(self-contact-benchmarks PRIVATE
  "$<$<CONFIG:Release>:-O3>")
