#include "framework/engine/klu_kept_analysis.hpp"

#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <new>
#include <string>
#include <utility>

#include "framework/engine/error.hpp"

namespace flotilla {

namespace {

// The wrapper's content: SUNDIALS' KLU solver, which does the work, and a counter.
struct KeptAnalysis {
  SUNLinearSolver klu = nullptr;
  long analyses = 0;
  bool factor_afresh = false;  // the next setup factors anew on the kept analysis
};

KeptAnalysis& kept(SUNLinearSolver s) {
  return *static_cast<KeptAnalysis*>(s->content);
}

SUNLinearSolverContent_KLU klu_content(SUNLinearSolver s) {
  return static_cast<SUNLinearSolverContent_KLU>(kept(s).klu->content);
}

SUNLinearSolver_Type get_type(SUNLinearSolver) {
  return SUNLINEARSOLVER_DIRECT;
}
SUNLinearSolver_ID get_id(SUNLinearSolver) {
  return SUNLINEARSOLVER_KLU;
}

// SUNLinSolInitialize_KLU sets first_factorize, so that the next setup analyses the
// pattern again; here it does so only without a usable analysis.
int initialize(SUNLinearSolver s) {
  SUNLinearSolverContent_KLU klu = klu_content(s);
  const bool usable =
      klu->symbolic != nullptr && klu->numeric != nullptr && klu->last_flag == SUNLS_SUCCESS;
  if (!usable) klu->first_factorize = 1;
  klu->last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

// What SUNDIALS' setup does after its analysis: a numeric factorisation of these values
// (klu_factor, pivoting afresh) on the analysis, here the kept one.
int factor_on_kept_analysis(SUNLinearSolverContent_KLU klu, SUNMatrix matrix) {
  if (klu->numeric != nullptr) sun_klu_free_numeric(&klu->numeric, &klu->common);
  klu->numeric =
      sun_klu_factor(SUNSparseMatrix_IndexPointers(matrix), SUNSparseMatrix_IndexValues(matrix),
                     SUNSparseMatrix_Data(matrix), klu->symbolic, &klu->common);
  klu->last_flag = klu->numeric == nullptr ? SUNLS_PACKAGE_FAIL_REC : SUNLS_SUCCESS;
  return klu->last_flag;
}

int setup(SUNLinearSolver s, SUNMatrix matrix) {
  KeptAnalysis& k = kept(s);
  const bool afresh = std::exchange(k.factor_afresh, false);
  if (klu_content(s)->first_factorize != 0)
    ++k.analyses;
  else if (afresh)
    return factor_on_kept_analysis(klu_content(s), matrix);
  return SUNLinSolSetup(k.klu, matrix);
}

int solve(SUNLinearSolver s, SUNMatrix matrix, N_Vector x, N_Vector b, realtype tolerance) {
  return SUNLinSolSolve(kept(s).klu, matrix, x, b, tolerance);
}

sunindextype last_flag(SUNLinearSolver s) {
  return SUNLinSolLastFlag(kept(s).klu);
}

int space(SUNLinearSolver s, long* real_words, long* integer_words) {
  return SUNLinSolSpace(kept(s).klu, real_words, integer_words);
}

int free_solver(SUNLinearSolver s) {
  if (s == nullptr) return SUNLS_SUCCESS;
  if (s->content != nullptr) {
    SUNLinSolFree(kept(s).klu);
    delete &kept(s);
    s->content = nullptr;
  }
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_klu_keeping_analysis(N_Vector y, SUNMatrix matrix, SUNContext context) {
  SUNLinearSolver klu = SUNLinSol_KLU(y, matrix, context);
  if (klu == nullptr) throw Error("cvode: SUNLinSol_KLU failed: cannot create the KLU solver");
  // AMD on A + A^T (KLU's own default; SUNDIALS' is COLAMD): the vessel's Jacobian is
  // an arrow (many weights, each coupled to a few velocities), which AMD factors with
  // little fill; COLAMD gives 6x the fill and 15x the refactorisation time here.
  const int ordering = SUNLinSol_KLUSetOrdering(klu, 0);
  SUNLinearSolver s = ordering == SUNLS_SUCCESS ? SUNLinSolNewEmpty(context) : nullptr;
  if (s != nullptr) s->content = new (std::nothrow) KeptAnalysis{klu, 0};
  if (s == nullptr || s->content == nullptr) {
    SUNLinSolFree(klu);
    SUNLinSolFreeEmpty(s);
    throw Error(ordering != SUNLS_SUCCESS
                    ? "cvode: SUNLinSol_KLUSetOrdering failed (flag " + std::to_string(ordering) +
                          ")"
                    : std::string("cvode: cannot allocate the KLU solver's wrapper"));
  }
  s->ops->gettype = get_type;
  s->ops->getid = get_id;
  s->ops->initialize = initialize;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = last_flag;
  s->ops->space = space;
  s->ops->free = free_solver;
  return s;
}

long klu_symbolic_analyses(SUNLinearSolver solver) {
  return kept(solver).analyses;
}

void klu_start_afresh(SUNLinearSolver solver) {
  kept(solver).analyses = 0;
  kept(solver).factor_afresh = true;
}

}  // namespace flotilla
