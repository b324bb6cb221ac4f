#include "dynamics/erk_integrator.h"

#include <arkode/arkode_butcher.h>
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "dynamics/serial_vector_ops.h"
#include "dynamics/sundials_handles.h"
#include "dynamics/verner_9_8.h"

namespace gyrophase {
namespace {

using sundials_handles::ContextHandle;
using sundials_handles::VectorHandle;

struct ErkMemoryDeleter {
  void operator()(void* mem) const { ERKStepFree(&mem); }
};
struct TableDeleter {
  void operator()(ARKodeButcherTable t) const { ARKodeButcherTable_Free(t); }
};
using ErkMemoryHandle = std::unique_ptr<void, ErkMemoryDeleter>;
using TableHandle = std::unique_ptr<std::remove_pointer_t<ARKodeButcherTable>, TableDeleter>;

std::string FlagName(int flag) {
  char* name = ERKStepGetReturnFlagName(flag);
  std::string result = name ? name : "unknown flag";
  std::free(name);
  return result;
}

// Verner's tableau as ARKODE's user table (ARKodeButcherTable_Create copies the arrays).
TableHandle VernerTable() {
  const verner_9_8::Tableau& v = verner_9_8::Coefficients();
  constexpr int s = verner_9_8::kStages;
  std::vector<double> a, c(v.c.begin(), v.c.end()), b(v.b.begin(), v.b.end()),
      b_hat(v.b_hat.begin(), v.b_hat.end());
  for (const auto& row : v.a) a.insert(a.end(), row.begin(), row.end());
  TableHandle table(ARKodeButcherTable_Create(s, verner_9_8::kOrder, verner_9_8::kEmbeddedOrder,
                                              c.data(), a.data(), b.data(), b_hat.data()));
  if (!table) throw CvodeError("ARKODE ARKodeButcherTable_Create failed", -1);
  return table;
}

}  // namespace

struct ErkIntegrator::Impl {
  OdeRightHandSide f;
  OdeRootFunctions g;
  int size = 0;
  int root_count = 0;
  std::vector<double> state;
  sundials_handles::CallbackGuard callbacks;
  std::string last_message;  // from ARKODE's error handler
  double horizon = 0.0;      // a time ahead, for ARKODE's direction and first-step estimate
  long max_steps = kDefaultMaxSteps;
  long steps = 0;
  // The start of the last internal step and y there (exact: a step end or the start), and the
  // time of State(). A root return lies inside a step: the start stays that of the step, so
  // that values after the root still come from an exact state, not from the interpolant.
  double t_previous = 0.0;
  std::vector<double> state_previous;
  double t_now = 0.0;
  bool inside_step = false;  // the last return was a root
  long output_rhs = 0;       // right-hand sides of the output steps

  ContextHandle context;
  VectorHandle y;
  VectorHandle atol;
  TableHandle table;
  ErkMemoryHandle memory;
  VectorHandle output_y;        // the output stepper's state
  ErkMemoryHandle output_step;  // one fixed step of the same pair, for values between steps

  void Check(int flag, const char* function) {
    callbacks.RethrowIfAny();
    if (flag >= 0) return;
    double t = 0.0;
    if (memory) ERKStepGetCurrentTime(memory.get(), &t);
    std::ostringstream msg;
    msg.precision(17);
    msg << "ARKODE " << function << " failed with " << FlagName(flag) << " (flag " << flag
        << ") at t = " << t << " s";
    if (!last_message.empty()) msg << ": " << last_message;
    if (flag == ARK_ERR_FAILURE || flag == ARK_CONV_FAILURE)
      throw StepFailureError(msg.str(), flag);
    throw CvodeError(msg.str(), flag);
  }

  // One fixed step of the pair from the start of the last step to t: a value of the method's
  // order 9, where ARKODE's interpolant has degree 5.
  std::vector<double> StepFromStart(double t) {
    Impl& m = *this;
    if (!m.output_step) {
      m.output_y.reset(N_VClone(m.y.get()));
      if (!m.output_y) throw CvodeError("SUNDIALS N_VClone failed", -1);
      std::copy(m.state_previous.begin(), m.state_previous.end(),
                N_VGetArrayPointer(m.output_y.get()));
      m.output_step.reset(
          ERKStepCreate(&Impl::Rhs, m.t_previous, m.output_y.get(), m.context.get()));
      if (!m.output_step) throw CvodeError("ARKODE ERKStepCreate failed", -1);
      void* out = m.output_step.get();
      m.Check(ERKStepSetErrHandlerFn(out, &Impl::ErrorHandler, &m), "ERKStepSetErrHandlerFn");
      m.Check(ERKStepSetUserData(out, &m), "ERKStepSetUserData");
      m.Check(ERKStepSetTable(out, m.table.get()), "ERKStepSetTable");
    } else {
      std::copy(m.state_previous.begin(), m.state_previous.end(),
                N_VGetArrayPointer(m.output_y.get()));
      m.Check(ERKStepReInit(m.output_step.get(), &Impl::Rhs, m.t_previous, m.output_y.get()),
              "ERKStepReInit");
    }
    void* out = m.output_step.get();
    m.Check(ERKStepSetFixedStep(out, t - m.t_previous), "ERKStepSetFixedStep");
    m.Check(ERKStepSetStopTime(out, t), "ERKStepSetStopTime");
    double reached = 0.0;
    m.Check(ERKStepEvolve(out, t, m.output_y.get(), &reached, ARK_ONE_STEP), "ERKStepEvolve");
    long rhs = 0;
    m.Check(ERKStepGetNumRhsEvals(out, &rhs), "ERKStepGetNumRhsEvals");
    m.output_rhs += rhs;
    const double* values = N_VGetArrayPointer(m.output_y.get());
    return std::vector<double>(values, values + m.size);
  }

  // t within rounding of the step end `end`, on the scale of the last step's times, taken as
  // that end: ARKODE refuses a step from t0 to a tout closer than 2 ulp, and the states would
  // differ by f·Δt, at rounding level.
  bool Close(double t, double end) const {
    const double scale = std::max({std::abs(t), std::abs(t_previous), std::abs(t_now)});
    return std::abs(t - end) <= 16.0 * std::numeric_limits<double>::epsilon() * scale;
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
  static void ErrorHandler(int /*code*/, const char* module, const char* function, char* msg,
                           void* user_data) {
    Impl& self = Of(user_data);
    self.last_message = std::string(module) + "::" + function + ": " + msg;
  }
};

ErkIntegrator::ErkIntegrator(OdeRightHandSide f, double t0, const std::vector<double>& y0,
                             const ErkOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.f = std::move(f);
  m.size = static_cast<int>(y0.size());
  m.state = y0;
  m.state_previous = y0;
  m.t_previous = m.t_now = t0;
  if (options.atol.size() != y0.size())
    throw std::invalid_argument("ErkIntegrator: atol needs one value per component");
  if (options.max_steps <= 0 || options.max_steps_per_call <= 0 || !(options.min_step >= 0.0))
    throw std::invalid_argument(
        "ErkIntegrator: max_steps, max_steps_per_call > 0 and min_step >= 0 needed");
  m.max_steps = options.max_steps;

  SUNContext context = nullptr;
  if (SUNContext_Create(nullptr, &context) != 0 || !context)
    throw CvodeError("SUNDIALS SUNContext_Create failed", -1);
  m.context.reset(context);
  const sunindextype n = m.size;
  m.y.reset(N_VNew_Serial(n, context));
  m.atol.reset(N_VNew_Serial(n, context));
  if (!m.y || !m.atol) throw CvodeError("SUNDIALS N_VNew_Serial failed", -1);
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(m.y.get()));
  InstallDirectSerialOps(m.y.get());  // before ERKStepCreate: its clones copy the table
  std::copy(options.atol.begin(), options.atol.end(), N_VGetArrayPointer(m.atol.get()));
  m.table = VernerTable();

  m.memory.reset(ERKStepCreate(&Impl::Rhs, t0, m.y.get(), context));
  if (!m.memory) throw CvodeError("ARKODE ERKStepCreate failed", -1);
  void* mem = m.memory.get();
  m.Check(ERKStepSetErrHandlerFn(mem, &Impl::ErrorHandler, &m), "ERKStepSetErrHandlerFn");
  m.Check(ERKStepSetUserData(mem, &m), "ERKStepSetUserData");
  m.Check(ERKStepSetTable(mem, m.table.get()), "ERKStepSetTable");
  m.Check(ERKStepSVtolerances(mem, options.rtol, m.atol.get()), "ERKStepSVtolerances");
  m.Check(ERKStepSetMaxNumSteps(mem, options.max_steps_per_call), "ERKStepSetMaxNumSteps");
  if (options.min_step > 0.0)
    m.Check(ERKStepSetMinStep(mem, options.min_step), "ERKStepSetMinStep");
  m.horizon = t0 + 1.0;
}

ErkIntegrator::~ErkIntegrator() = default;

int ErkIntegrator::Size() const { return impl_->size; }

void ErkIntegrator::SetStopTime(double t_stop) {
  impl_->horizon = t_stop;
  impl_->Check(ERKStepSetStopTime(impl_->memory.get(), t_stop), "ERKStepSetStopTime");
}

void ErkIntegrator::SetRootFunctions(int count, OdeRootFunctions g,
                                     const std::vector<int>& directions) {
  Impl& m = *impl_;
  m.g = std::move(g);
  m.root_count = count;
  m.Check(ERKStepRootInit(m.memory.get(), count, count > 0 ? &Impl::Roots : nullptr),
          "ERKStepRootInit");
  if (count > 0) {
    std::vector<int> dirs = directions;
    dirs.resize(static_cast<size_t>(count), 0);
    m.Check(ERKStepSetRootDirection(m.memory.get(), dirs.data()), "ERKStepSetRootDirection");
    m.Check(ERKStepSetNoInactiveRootWarn(m.memory.get()), "ERKStepSetNoInactiveRootWarn");
  }
}

ErkIntegrator::StepResult ErkIntegrator::Step() {
  Impl& m = *impl_;
  StepResult result;
  m.last_message.clear();
  if (m.steps >= m.max_steps) {
    double t = 0.0, h = 0.0;
    ERKStepGetCurrentTime(m.memory.get(), &t);
    ERKStepGetLastStep(m.memory.get(), &h);
    sundials_handles::ThrowStepBudgetSpent(m.max_steps, m.steps, t, h);
  }
  const int flag = ERKStepEvolve(m.memory.get(), m.horizon, m.y.get(), &result.t, ARK_ONE_STEP);
  ++m.steps;
  m.Check(flag, "ERKStepEvolve");
  if (!m.inside_step) {
    m.t_previous = m.t_now;
    m.state_previous.swap(m.state);
  }
  m.t_now = result.t;
  m.inside_step = flag == ARK_ROOT_RETURN;
  const double* y = N_VGetArrayPointer(m.y.get());
  m.state.assign(y, y + m.size);
  if (flag == ARK_ROOT_RETURN) {
    // ARKODE gives y at the root from its interpolant: the fixed step is of order 9.
    if (!m.Close(result.t, m.t_previous)) m.state = m.StepFromStart(result.t);
    result.kind = StepKind::kRoot;
    result.roots.assign(static_cast<size_t>(m.root_count), 0);
    m.Check(ERKStepGetRootInfo(m.memory.get(), result.roots.data()), "ERKStepGetRootInfo");
  } else if (flag == ARK_TSTOP_RETURN) {
    result.kind = StepKind::kStopTime;
  }
  return result;
}

long ErkIntegrator::StepsTaken() const { return impl_->steps; }

const std::vector<double>& ErkIntegrator::State() const { return impl_->state; }

std::vector<double> ErkIntegrator::Interpolate(double t) const {
  Impl& m = *impl_;
  m.last_message.clear();
  if (m.Close(t, m.t_now)) return m.state;
  if (m.Close(t, m.t_previous)) return m.state_previous;
  if (!(t > std::min(m.t_previous, m.t_now) && t < std::max(m.t_previous, m.t_now))) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "ErkIntegrator::Interpolate: t = " << t << " s lies outside the last step ["
        << m.t_previous << ", " << m.t_now << "] s";
    throw CvodeError(msg.str(), ARK_BAD_T);
  }
  return m.StepFromStart(t);
}

CvodeStatistics ErkIntegrator::Statistics() const {
  Impl& m = *impl_;
  void* mem = m.memory.get();
  CvodeStatistics s;
  long explicit_rhs = 0;
  m.Check(ERKStepGetNumSteps(mem, &s.steps), "ERKStepGetNumSteps");
  m.Check(ERKStepGetNumRhsEvals(mem, &explicit_rhs), "ERKStepGetNumRhsEvals");
  s.rhs_evaluations = explicit_rhs + m.output_rhs;
  m.Check(ERKStepGetNumErrTestFails(mem, &s.error_test_failures), "ERKStepGetNumErrTestFails");
  if (m.root_count > 0)
    m.Check(ERKStepGetNumGEvals(mem, &s.root_evaluations), "ERKStepGetNumGEvals");
  if (s.steps > 0) {
    s.last_order = verner_9_8::kOrder;
    m.Check(ERKStepGetLastStep(mem, &s.last_step), "ERKStepGetLastStep");
  }
  return s;
}

}  // namespace gyrophase
