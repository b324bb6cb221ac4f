#pragma once
// Owning handles of the SUNDIALS objects the integrators hold (dynamics/cvode_integrator.cpp,
// dynamics/erk_integrator.cpp), each freed by its own destructor function. Internal to the
// dynamics room: only its SUNDIALS translation units include this header.

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>
#include <sundials/sundials_nvector.h>

#include <exception>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>

#include "dynamics/cvode_integrator.h"

namespace gyrophase::sundials_handles {

struct ContextDeleter {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct NonlinearSolverDeleter {
  void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};

using ContextHandle = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorHandle = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixHandle = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolverHandle =
    std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
using NonlinearSolverHandle =
    std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinearSolverDeleter>;

// An exception thrown by a user callback, held across the C library: Run() returns -1 (an
// unrecoverable failure, which stops the step) and keeps the exception; RethrowIfAny()
// rethrows it unchanged from the wrapper call that ran the step.
struct CallbackGuard {
  std::exception_ptr error;

  template <typename Callback>
  int Run(Callback&& callback) {
    try {
      callback();
      return 0;
    } catch (...) {
      error = std::current_exception();
      return -1;
    }
  }
  void RethrowIfAny() {
    if (!error) return;
    std::exception_ptr e = error;
    error = nullptr;
    std::rethrow_exception(e);
  }
};

// The total step budget spent: max_steps Step() calls reached t (s), the last step h (s).
[[noreturn]] inline void ThrowStepBudgetSpent(long max_steps, long steps, double t, double h) {
  std::ostringstream msg;
  msg.precision(6);
  msg << "the step budget of " << max_steps << " steps is spent at t = " << t << " s (last step "
      << h << " s)";
  throw StepBudgetError(msg.str(), steps, t);
}

}  // namespace gyrophase::sundials_handles
