# invertible-elasticity: energetically consistent invertible elasticity
# (Stomakhin, Howes, Schroeder, Teran, SCA 2012) on deal.II 9.4.
cmake_minimum_required(VERSION 3.13.4)

# deal.II 9.4 exactly: solver/sundials_support.h reaches private members of
# its SUNDIALS wrappers and stops the build (#error) with another version.
find_package(deal.II 9.4.0 QUIET
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} ../ ../../ $ENV{DEAL_II_DIR})
if(NOT ${deal.II_FOUND})
  message(FATAL_ERROR "\n*** Could not find deal.II 9.4. On Debian 12: "
    "apt-get install libdeal.ii-dev (scripts/setup does this), or pass "
    "-DDEAL_II_DIR=/path/to/deal.II.\n")
endif()

foreach(_feature MPI P4EST TRILINOS SUNDIALS)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR "\n*** deal.II was built without ${_feature} support "
      "(DEAL_II_WITH_${_feature} = OFF); invertible-elasticity needs it. Use "
      "Debian's libdeal.ii-dev or reconfigure deal.II with -DDEAL_II_WITH_${_feature}=ON.\n")
  endif()
endforeach()
if(NOT DEAL_II_TRILINOS_WITH_SACADO)
  message(FATAL_ERROR "\n*** deal.II's Trilinos has no Sacado; invertible-elasticity needs it.\n")
endif()

# The Debian package defaults to Debug; this project defaults to Release.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Debug or Release" FORCE)
endif()

deal_ii_initialize_cached_variables()
project(invertible-elasticity CXX)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

file(GLOB_RECURSE _library_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM _library_sources ${CMAKE_SOURCE_DIR}/source/main.cc)

# One shared library (a shared library keeps the static registration of
# energies: a static archive would let the linker drop unreferenced models).
add_library(invertible-elasticity-lib SHARED ${_library_sources})
set_target_properties(invertible-elasticity-lib PROPERTIES OUTPUT_NAME invertible_elasticity)
target_include_directories(invertible-elasticity-lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
# Eigen (header-only) for the symmetric eigensolver of the contact
# Hessians' projection.
target_link_libraries(invertible-elasticity-lib Eigen3::Eigen)
# Where the primary-contour tool finds its plotting script (only that file
# gets the absolute path, so that the other objects do not depend on where
# the checkout is and a compiler cache can share them between checkouts).
set_source_files_properties(${CMAKE_SOURCE_DIR}/source/app/primary_contour.cc
  PROPERTIES COMPILE_DEFINITIONS
  "INVERTIBLE_ELASTICITY_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
deal_ii_setup_target(invertible-elasticity-lib)
# The per-quadrature-point kernels are small fixed-size loops that GCC
# vectorises only beyond -O2's "very cheap" cost model.
set_source_files_properties(
  ${CMAKE_SOURCE_DIR}/source/kinematics/signed_svd.cc
  ${CMAKE_SOURCE_DIR}/source/material/hyperelastic_material.cc
  ${CMAKE_SOURCE_DIR}/source/assembly/terms.cc
  PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release>:-O3>")

add_executable(invertible-elasticity ${CMAKE_SOURCE_DIR}/source/main.cc)
deal_ii_setup_target(invertible-elasticity)
target_link_libraries(invertible-elasticity invertible-elasticity-lib)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(benchmarks)
else()
  message(STATUS "Google Benchmark not found: benchmarks are not built")
endif()

enable_testing()
add_subdirectory(tests)
