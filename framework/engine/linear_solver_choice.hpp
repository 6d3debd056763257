#pragma once
// Which linear solver a run's Newton iteration uses: the solver settings' choice, with
// `auto` resolved by the number of states (the one place of that rule).
//
// For BDF, `auto` takes the dense solver up to kDenseAutomaticLimit states, the sparse
// direct solver (KLU, with the Jacobian's pattern from the diagram) up to
// kSparseAutomaticLimit, and matrix-free GMRES above. Adams and RK4 need none.
#include "framework/engine/solver_settings.hpp"
#include "framework/engine/sparsity_pattern.hpp"

namespace flotilla {

// Up to this many states, auto takes the dense solver: its n right-hand sides and O(n^3)
// factorisation per Jacobian cost less there than the bookkeeping of a sparse one.
inline constexpr int kDenseAutomaticLimit = 64;
// Above this many, auto takes matrix-free GMRES: KLU's factors and the Jacobian outgrow
// the caches and its cost per state rises (measured on the formation: KLU is 20 % faster
// than GMRES at 50 vessels, 5150 states, and 20 % slower at 1000 vessels, 103000 states;
// GMRES' cost per state stays flat). See README, Performance.
inline constexpr int kSparseAutomaticLimit = 40000;

// Whether the solver `settings` ask for, for `size` states, would use the Jacobian's
// sparsity pattern (so that the caller computes it only then).
bool wants_jacobian_pattern(const SolverSettings& settings, int size);

// The linear solver `settings` asks for, with kAutomatic resolved for a system of `size`
// states whose Jacobian has `pattern` (nullptr: unknown, and auto does not take klu).
LinearSolver resolve_linear_solver(const SolverSettings& settings, int size,
                                   const SparsityPattern* pattern);

}  // namespace flotilla
