#include "framework/engine/linear_solver_choice.hpp"

namespace flotilla {

bool wants_jacobian_pattern(const SolverSettings& settings, int size) {
  if (settings.linear_solver == LinearSolver::kSparse) return true;
  return settings.linear_solver == LinearSolver::kAutomatic && settings.method == Method::kBdf &&
         size > kDenseAutomaticLimit && size <= kSparseAutomaticLimit;
}

LinearSolver resolve_linear_solver(const SolverSettings& settings, int size,
                                   const SparsityPattern* pattern) {
  if (settings.linear_solver != LinearSolver::kAutomatic) return settings.linear_solver;
  if (settings.method != Method::kBdf) return LinearSolver::kNone;
  if (size > kSparseAutomaticLimit) return LinearSolver::kKrylov;
  if (size <= kDenseAutomaticLimit || pattern == nullptr) return LinearSolver::kDense;
  return LinearSolver::kSparse;
}

}  // namespace flotilla
