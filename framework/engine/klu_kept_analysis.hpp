#pragma once
// SUNDIALS' KLU linear solver, keeping its symbolic analysis across CVodeReInit.
//
// CVODE initialises its linear solver at the first step after every (re)initialisation,
// and SUNLinSolInitialize_KLU then discards KLU's symbolic analysis (the AMD ordering and
// block structure of the pattern): a run re-initialised at every sample hit re-orders the
// same pattern hundreds of times. The Jacobian's pattern is fixed for a run (the system's
// sparsity pattern), so this solver keeps the analysis and refactors the new values on it
// (klu_refactor, with SUNDIALS' own fallback to a fresh numeric factorisation when the
// refactorisation's condition estimate is poor). It analyses afresh only when no analysis
// exists yet or the last setup failed, and factors anew on it at the start of a new run.
struct _generic_N_Vector;
struct _generic_SUNLinearSolver;
struct _generic_SUNMatrix;
struct _SUNContext;

namespace flotilla {

// A KLU solver (AMD ordering) for the CSC matrix `matrix`; throws Error naming the
// SUNDIALS call that failed. Freed by SUNLinSolFree like any SUNDIALS solver.
_generic_SUNLinearSolver* make_klu_keeping_analysis(_generic_N_Vector* y,
                                                    _generic_SUNMatrix* matrix,
                                                    _SUNContext* context);

// The symbolic analyses the solver made (klu_analyze calls) since it was made or started
// afresh.
long klu_symbolic_analyses(_generic_SUNLinearSolver* solver);

// For a new run (a sweep's next case) on the same pattern: the count starts from zero and
// the next setup factors the matrix anew (klu_factor, pivoting on its values) on the kept
// analysis, as the first setup after an analysis does: the run's numbers do not depend on
// the factorisation the last run ended with.
void klu_start_afresh(_generic_SUNLinearSolver* solver);

}  // namespace flotilla
