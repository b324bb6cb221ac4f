#include "dynamics/cvode_integrator.h"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <cvode/cvode_proj.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <type_traits>

#include "dynamics/serial_vector_ops.h"
#include "dynamics/sundials_handles.h"

namespace gyrophase {

static_assert(std::is_same_v<sunrealtype, double>, "gyrophase needs double-precision SUNDIALS");

namespace {

using sundials_handles::ContextHandle;
using sundials_handles::LinearSolverHandle;
using sundials_handles::MatrixHandle;
using sundials_handles::NonlinearSolverHandle;
using sundials_handles::VectorHandle;

struct CvodeMemoryDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};
using CvodeMemoryHandle = std::unique_ptr<void, CvodeMemoryDeleter>;

std::string FlagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string result = name ? name : "unknown flag";
  std::free(name);
  return result;
}

}  // namespace

struct CvodeIntegrator::Impl {
  OdeRightHandSide f;
  OdeRootFunctions g;
  OdeProjection projection;
  int size = 0;
  int root_count = 0;
  std::vector<double> state;
  sundials_handles::CallbackGuard callbacks;
  std::string last_message;  // from CVODE's error handler
  double horizon = 0.0;      // a time ahead, for CVODE's first-step estimate
  long max_steps = kDefaultMaxSteps;
  long steps = 0;  // Step() calls so far (internal steps and root returns)

  // Destroyed in reverse order: the CVODE memory before the solvers, the solvers before the
  // vectors, everything before the context.
  ContextHandle context;
  VectorHandle y;
  VectorHandle atol;
  VectorHandle dky;
  MatrixHandle matrix;
  LinearSolverHandle linear_solver;
  NonlinearSolverHandle nonlinear_solver;
  CvodeMemoryHandle memory;

  void Check(int flag, const char* function) {
    callbacks.RethrowIfAny();
    if (flag >= 0) return;
    double t = 0.0;
    if (memory) CVodeGetCurrentTime(memory.get(), &t);
    std::ostringstream msg;
    msg.precision(17);
    msg << "CVODE " << function << " failed with " << FlagName(flag) << " (flag " << flag
        << ") at t = " << t << " s";
    if (!last_message.empty()) msg << ": " << last_message;
    if (flag == CV_ERR_FAILURE || flag == CV_CONV_FAILURE) throw StepFailureError(msg.str(), flag);
    throw CvodeError(msg.str(), flag);
  }

  static Impl& Of(void* user_data) { return *static_cast<Impl*>(user_data); }

  static int Rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
    Impl& self = Of(user_data);
    return self.callbacks.Run([&] { self.f(t, SerialData(y), SerialData(ydot)); });
  }
  static int Roots(sunrealtype t, N_Vector y, sunrealtype* gout, void* user_data) {
    Impl& self = Of(user_data);
    return self.callbacks.Run([&] { self.g(t, SerialData(y), gout); });
  }
  static int Project(sunrealtype t, N_Vector y, N_Vector correction, sunrealtype /*eps*/,
                     N_Vector err, void* user_data) {
    Impl& self = Of(user_data);
    return self.callbacks.Run([&] {
      self.projection(t, N_VGetArrayPointer(y), N_VGetArrayPointer(correction),
                      err ? N_VGetArrayPointer(err) : nullptr);
    });
  }
  static void ErrorHandler(int /*code*/, const char* module, const char* function, char* msg,
                           void* user_data) {
    Impl& self = Of(user_data);
    self.last_message = std::string(module) + "::" + function + ": " + msg;
  }
};

std::string_view ToString(IntegrationMethod method) {
  switch (method) {
    case IntegrationMethod::kAdams:
      return "adams";
    case IntegrationMethod::kBdf:
      return "bdf";
    case IntegrationMethod::kVerner98:
      return "verner98";
  }
  return "?";
}

std::string_view IntegratorLibrary(IntegrationMethod method) {
  return method == IntegrationMethod::kVerner98 ? "SUNDIALS ARKODE (ERKStep)" : "SUNDIALS CVODE";
}

std::optional<IntegrationMethod> ParseIntegrationMethod(std::string_view name) {
  for (IntegrationMethod m :
       {IntegrationMethod::kAdams, IntegrationMethod::kBdf, IntegrationMethod::kVerner98})
    if (name == ToString(m)) return m;
  return std::nullopt;
}

CvodeIntegrator::CvodeIntegrator(OdeRightHandSide f, double t0, const std::vector<double>& y0,
                                 const CvodeOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.f = std::move(f);
  m.size = static_cast<int>(y0.size());
  m.state = y0;
  if (options.atol.size() != y0.size())
    throw std::invalid_argument("CvodeIntegrator: atol needs one value per component");
  if (options.max_steps <= 0 || options.max_steps_per_call <= 0 || !(options.min_step >= 0.0))
    throw std::invalid_argument(
        "CvodeIntegrator: max_steps, max_steps_per_call > 0 and min_step >= 0 needed");
  m.max_steps = options.max_steps;
  if (options.method == IntegrationMethod::kVerner98)
    throw std::invalid_argument("CvodeIntegrator: Verner 9(8) is ErkIntegrator's method");

  SUNContext context = nullptr;
  if (SUNContext_Create(nullptr, &context) != 0 || !context)
    throw CvodeError("SUNDIALS SUNContext_Create failed", CV_MEM_FAIL);
  m.context.reset(context);
  const sunindextype n = m.size;
  m.y.reset(N_VNew_Serial(n, context));
  m.atol.reset(N_VNew_Serial(n, context));
  m.dky.reset(N_VNew_Serial(n, context));
  if (!m.y || !m.atol || !m.dky) throw CvodeError("SUNDIALS N_VNew_Serial failed", CV_MEM_FAIL);
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(m.y.get()));
  InstallDirectSerialOps(m.y.get());  // before CVodeInit: its clones copy the table
  std::copy(options.atol.begin(), options.atol.end(), N_VGetArrayPointer(m.atol.get()));

  const bool bdf = options.method == IntegrationMethod::kBdf;
  m.memory.reset(CVodeCreate(bdf ? CV_BDF : CV_ADAMS, context));
  if (!m.memory) throw CvodeError("CVODE CVodeCreate failed", CV_MEM_FAIL);
  void* mem = m.memory.get();
  m.Check(CVodeSetErrHandlerFn(mem, &Impl::ErrorHandler, &m), "CVodeSetErrHandlerFn");
  m.Check(CVodeSetUserData(mem, &m), "CVodeSetUserData");
  m.Check(CVodeInit(mem, &Impl::Rhs, t0, m.y.get()), "CVodeInit");
  m.Check(CVodeSVtolerances(mem, options.rtol, m.atol.get()), "CVodeSVtolerances");
  m.Check(CVodeSetMaxNumSteps(mem, options.max_steps_per_call), "CVodeSetMaxNumSteps");
  if (options.min_step > 0.0) m.Check(CVodeSetMinStep(mem, options.min_step), "CVodeSetMinStep");
  if (bdf) {
    m.matrix.reset(SUNDenseMatrix(n, n, context));
    if (!m.matrix) throw CvodeError("SUNDIALS SUNDenseMatrix failed", CV_MEM_FAIL);
    m.linear_solver.reset(SUNLinSol_Dense(m.y.get(), m.matrix.get(), context));
    if (!m.linear_solver) throw CvodeError("SUNDIALS SUNLinSol_Dense failed", CV_MEM_FAIL);
    m.nonlinear_solver.reset(SUNNonlinSol_Newton(m.y.get(), context));
  } else {
    m.nonlinear_solver.reset(SUNNonlinSol_FixedPoint(m.y.get(), 0, context));
  }
  if (!m.nonlinear_solver)
    throw CvodeError("SUNDIALS nonlinear solver creation failed", CV_MEM_FAIL);
  m.Check(CVodeSetNonlinearSolver(mem, m.nonlinear_solver.get()), "CVodeSetNonlinearSolver");
  if (bdf)
    m.Check(CVodeSetLinearSolver(mem, m.linear_solver.get(), m.matrix.get()),
            "CVodeSetLinearSolver");
  m.horizon = t0 + 1.0;
}

CvodeIntegrator::~CvodeIntegrator() = default;

int CvodeIntegrator::Size() const { return impl_->size; }

void CvodeIntegrator::SetStopTime(double t_stop) {
  impl_->horizon = t_stop;
  impl_->Check(CVodeSetStopTime(impl_->memory.get(), t_stop), "CVodeSetStopTime");
}

void CvodeIntegrator::SetRootFunctions(int count, OdeRootFunctions g,
                                       const std::vector<int>& directions) {
  Impl& m = *impl_;
  m.g = std::move(g);
  m.root_count = count;
  m.Check(CVodeRootInit(m.memory.get(), count, count > 0 ? &Impl::Roots : nullptr),
          "CVodeRootInit");
  if (count > 0) {
    std::vector<int> dirs = directions;
    dirs.resize(static_cast<size_t>(count), 0);
    m.Check(CVodeSetRootDirection(m.memory.get(), dirs.data()), "CVodeSetRootDirection");
    m.Check(CVodeSetNoInactiveRootWarn(m.memory.get()), "CVodeSetNoInactiveRootWarn");
  }
}

void CvodeIntegrator::SetProjection(OdeProjection projection) {
  Impl& m = *impl_;
  m.projection = std::move(projection);
  m.Check(CVodeSetProjFn(m.memory.get(), &Impl::Project), "CVodeSetProjFn");
}

CvodeIntegrator::StepResult CvodeIntegrator::Step() {
  Impl& m = *impl_;
  StepResult result;
  m.last_message.clear();
  if (m.steps >= m.max_steps) {
    double t = 0.0, h = 0.0;
    CVodeGetCurrentTime(m.memory.get(), &t);
    CVodeGetLastStep(m.memory.get(), &h);
    sundials_handles::ThrowStepBudgetSpent(m.max_steps, m.steps, t, h);
  }
  // In CV_ONE_STEP mode tout only gives the direction and scale of the first step.
  const int flag = CVode(m.memory.get(), m.horizon, m.y.get(), &result.t, CV_ONE_STEP);
  ++m.steps;
  m.Check(flag, "CVode");
  const double* y = N_VGetArrayPointer(m.y.get());
  std::copy(y, y + m.size, m.state.begin());
  if (flag == CV_ROOT_RETURN) {
    result.kind = StepKind::kRoot;
    result.roots.assign(static_cast<size_t>(m.root_count), 0);
    m.Check(CVodeGetRootInfo(m.memory.get(), result.roots.data()), "CVodeGetRootInfo");
  } else if (flag == CV_TSTOP_RETURN) {
    result.kind = StepKind::kStopTime;
  }
  return result;
}

long CvodeIntegrator::StepsTaken() const { return impl_->steps; }

const std::vector<double>& CvodeIntegrator::State() const { return impl_->state; }

std::vector<double> CvodeIntegrator::Interpolate(double t) const {
  Impl& m = *impl_;
  m.last_message.clear();
  m.Check(CVodeGetDky(m.memory.get(), t, 0, m.dky.get()), "CVodeGetDky");
  const double* y = N_VGetArrayPointer(m.dky.get());
  return std::vector<double>(y, y + m.size);
}

CvodeStatistics CvodeIntegrator::Statistics() const {
  Impl& m = *impl_;
  void* mem = m.memory.get();
  CvodeStatistics s;
  m.Check(CVodeGetNumSteps(mem, &s.steps), "CVodeGetNumSteps");
  m.Check(CVodeGetNumRhsEvals(mem, &s.rhs_evaluations), "CVodeGetNumRhsEvals");
  m.Check(CVodeGetNumErrTestFails(mem, &s.error_test_failures), "CVodeGetNumErrTestFails");
  m.Check(CVodeGetNumNonlinSolvConvFails(mem, &s.nonlinear_convergence_failures),
          "CVodeGetNumNonlinSolvConvFails");
  if (m.root_count > 0) m.Check(CVodeGetNumGEvals(mem, &s.root_evaluations), "CVodeGetNumGEvals");
  if (m.projection) m.Check(CVodeGetNumProjEvals(mem, &s.projections), "CVodeGetNumProjEvals");
  if (s.steps > 0) {
    m.Check(CVodeGetLastOrder(mem, &s.last_order), "CVodeGetLastOrder");
    m.Check(CVodeGetLastStep(mem, &s.last_step), "CVodeGetLastStep");
  }
  return s;
}

}  // namespace gyrophase
