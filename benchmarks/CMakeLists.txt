# Google Benchmark programs, built by the normal build and never run by the
# tests. Results and the commands that produced them: doc/benchmarks.md.
add_executable(constitutive-benchmarks
  ${CMAKE_CURRENT_SOURCE_DIR}/svd.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/material_point.cc)
deal_ii_setup_target(constitutive-benchmarks)
target_link_libraries(constitutive-benchmarks
  invertible-elasticity-lib Eigen3::Eigen benchmark::benchmark_main)
# The same optimisation as the library's kernels, so the baselines compete
# on equal terms.
target_compile_options(constitutive-benchmarks PRIVATE "$<$<CONFIG:Release>:-O3>")
