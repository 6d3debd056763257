#pragma once
// Owning handles for SUNDIALS objects (context, vectors, matrices, solvers, CVODE's
// memory): each is freed by its own SUNDIALS function when its handle goes, so that an
// integrator whose constructor throws half-way leaks nothing. The SUNDIALS headers are
// needed only where the handles are made (cvode_integrator.cpp).
#include <memory>

struct _generic_N_Vector;
struct _generic_SUNLinearSolver;
struct _generic_SUNMatrix;
struct _generic_SUNNonlinearSolver;
struct _SUNContext;

namespace flotilla {

struct SundialsDeleter {
  void operator()(_SUNContext* context) const;
  void operator()(_generic_N_Vector* vector) const;
  void operator()(_generic_SUNMatrix* matrix) const;
  void operator()(_generic_SUNLinearSolver* solver) const;
  void operator()(_generic_SUNNonlinearSolver* solver) const;
};

template <class T>
using SundialsHandle = std::unique_ptr<T, SundialsDeleter>;

// CVODE's solver memory (a void* that CVodeFree releases).
struct CvodeMemoryDeleter {
  void operator()(void* memory) const;
};
using CvodeMemory = std::unique_ptr<void, CvodeMemoryDeleter>;

}  // namespace flotilla
