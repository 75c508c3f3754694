#ifndef invertible_elasticity_base_vector_types_h
#define invertible_elasticity_base_vector_types_h

#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_vector.h>

namespace InvertibleElasticity
{
  /// The distributed vector of every part of the program (displacements,
  /// velocities, residuals, checkpoints): Trilinos's, laid out by the
  /// solid's locally owned (and, for ghosted copies, relevant) DoFs.
  using VectorType = dealii::TrilinosWrappers::MPI::Vector;

  /// The block vector of the first-order system [u; v] (IDA).
  using BlockVectorType = dealii::TrilinosWrappers::MPI::BlockVector;
} // namespace InvertibleElasticity

#endif
