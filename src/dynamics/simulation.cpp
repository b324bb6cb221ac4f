#include "dynamics/simulation.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "dynamics/erk_integrator.h"
#include "model/error.h"

namespace gyrophase {
namespace {

template <typename Value>
[[noreturn]] void Reject(const char* option, const Value& value, const std::string& allowed) {
  std::ostringstream msg;
  msg.precision(17);
  msg << "simulation option " << option << " = " << value << "; allowed: " << allowed;
  throw InputError(msg.str());
}

std::string Format(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out.precision(17);
  out << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

void ValidateInitialState(const AveragedState& s) {
  if (!s.K.allFinite() || !(s.K.norm() > 0.0))
    Reject("initial K (the kinetic moment, suspension axes)", Format(s.K),
           "a finite non-zero vector (L = |K| > 0; a spin Ω > 0)");
  if (!s.n.allFinite() || !(s.n.norm() > 0.0))
    Reject("initial n (the direction of L, body axes)", Format(s.n),
           "a finite non-zero vector ([spin] n = [x, y, z], not all zero)");
}

[[noreturn]] void RejectStepBudget(const SimulationOptions& o, long steps, double t,
                                   bool projected) {
  std::ostringstream msg;
  msg.precision(6);
  const double mean_step = t / static_cast<double>(steps);
  msg << "the averaged equations are too stiff for t_end = " << o.t_end << " s: " << steps
      << " steps of " << IntegratorLibrary(o.method) << " reached only t = " << t
      << " s (mean step " << mean_step << " s), ";
  if (projected)
    msg << "so the span needs about " << o.t_end / mean_step << " steps";
  else
    msg << "the whole step budget";
  msg << "; allowed: at most " << o.max_steps
      << " steps per run (a scene whose time scales are not far below t_end: e.g. a smaller "
         "[rotor] unbalance or a larger [suspension] gain, a shorter --t-end, looser "
         "--rtol/--atol)";
  throw InputError(msg.str());
}

// The integrator gave up on a step (StepFailureError): the scene's regime, not a bug, the
// motion is stiff where the method cannot follow it.
[[noreturn]] void RejectStiffRegime(const SimulationOptions& o, const StepFailureError& e) {
  std::ostringstream msg;
  msg << "the averaged equations are too stiff for --method " << ToString(o.method)
      << " at this scene: " << e.what() << "; allowed: a scene the method can integrate ("
      << (o.method == IntegrationMethod::kBdf ? "time scales not far below the suspension's"
                                              : "try --method bdf, which is made for stiff motion")
      << ", or looser --rtol/--atol)";
  throw InputError(msg.str());
}

// The packed state y = (K, n).
AveragedState Unpack(const double* y) {
  AveragedState s;
  s.K = Eigen::Vector3d(y[0], y[1], y[2]);
  s.n = Eigen::Vector3d(y[3], y[4], y[5]);
  return s;
}

// The problem as CVODE sees it: right-hand side with the sphere's radial relaxation, roots,
// projection.
class Problem {
 public:
  Problem(const AveragedEquations& eq, const SimulationOptions& o) : eq_(eq), options_(o) {
    const Eigen::Vector3d inv = eq.Rotor().inertia.cwiseInverse();
    inverse_inertia_spread_ = inv.maxCoeff() - inv.minCoeff();
  }

  void Rhs(const double* y, double* ydot) const {
    const AveragedState s = Unpack(y);
    const AveragedRates r = eq_.Rates(s);
    const double norm = r.n_norm, L = r.L;
    const double e2 = eq_.Rotor().unbalance * eq_.Rotor().unbalance;
    const double gamma = L * inverse_inertia_spread_ +
                         (std::abs(eq_.GravityMoment()) + e2 * std::abs(r.N1.real())) / L;
    const Eigen::Vector3d n_dot = r.n_dot - (gamma * (norm - 1.0) / norm) * s.n;
    for (int i = 0; i < 3; ++i) {
      ydot[i] = r.K_dot[i];
      ydot[3 + i] = n_dot[i];
    }
  }

  int RootCount() const {
    return static_cast<int>(StationaryRootCount()) + (options_.section_normal ? 1 : 0);
  }
  size_t StationaryRootCount() const {
    return options_.stationary_tolerance > 0.0 ? options_.stationary_speeds.size() : 0;
  }
  std::vector<int> RootDirections() const {
    std::vector<int> d(StationaryRootCount(), -1);  // entering the band
    if (options_.section_normal) d.push_back(+1);
    return d;
  }
  // ((Ω − Ωs)/Ωs)² − tol² per speed, then n · s.
  void Roots(const double* y, double* g) const {
    const AveragedState s = Unpack(y);
    const double omega = s.K.norm() / eq_.Rotor().mean_inertia;
    const double tol = options_.stationary_tolerance;
    size_t i = 0;
    for (; i < StationaryRootCount(); ++i) {
      const double target = options_.stationary_speeds[i];
      const double offset = (omega - target) / target;
      g[i] = offset * offset - tol * tol;
    }
    if (options_.section_normal) g[i] = s.n.dot(*options_.section_normal);
  }

  // Orthogonal projection of n onto the unit sphere; the error estimate loses its radial part.
  static void Project(const double* y, double* correction, double* err) {
    const Eigen::Vector3d n(y[3], y[4], y[5]);
    const Eigen::Vector3d unit = n.normalized();
    for (int i = 0; i < 3; ++i) {
      correction[i] = 0.0;
      correction[3 + i] = unit[i] - n[i];
    }
    if (err) {
      const Eigen::Vector3d e(err[3], err[4], err[5]);
      const Eigen::Vector3d tangent = e - e.dot(unit) * unit;
      for (int i = 0; i < 3; ++i) err[3 + i] = tangent[i];
    }
  }

 private:
  const AveragedEquations& eq_;
  const SimulationOptions& options_;
  double inverse_inertia_spread_ = 0.0;
};

TrajectorySample MakeSample(const AveragedEquations& eq, double t, const double* y,
                            double sigma_reference) {
  TrajectorySample sample;
  sample.t = t;
  sample.state = Unpack(y);
  sample.observed = eq.Observe(sample.state);
  sample.observed.sigma = ContinuedAngle(sample.observed.sigma, sigma_reference);
  return sample;
}

}  // namespace

std::string_view ToString(Termination termination) {
  switch (termination) {
    case Termination::kEndTime:
      return "t_end";
    case Termination::kStationarySpeed:
      return "stationary_speed";
  }
  return "?";
}

OutputTimes::OutputTimes(const SimulationOptions& o)
    : dt_(o.dt.value_or(o.t_end / 1000.0)),
      t_end_(o.t_end),
      count_(static_cast<long>(std::floor(o.t_end / dt_ * (1.0 + 1e-12)))) {
  last_ = std::min(static_cast<double>(count_) * dt_, t_end_) < t_end_ * (1.0 - 1e-12) ? count_ + 1
                                                                                       : count_;
}

double OutputTimes::operator[](std::size_t index) const {
  const auto k = static_cast<long>(index);
  return k >= last_ ? t_end_ : std::min(static_cast<double>(k) * dt_, t_end_);
}

void ValidateSimulationOptions(const SimulationOptions& o) {
  if (!(o.t_end > 0.0) || !(o.t_end <= kMaxSimulationTime))
    Reject("t_end", o.t_end, "a number > 0 and at most 1e9 (s, about 32 years)");
  if (o.dt) {
    if (!(*o.dt > 0.0) || !std::isfinite(*o.dt)) Reject("dt", *o.dt, "a finite number > 0 (s)");
    if (o.t_end / *o.dt > static_cast<double>(kMaxRows))
      Reject("dt", *o.dt,
             "at most " + std::to_string(kMaxRows) + " output rows, i.e. dt >= t_end / 1e7");
  }
  if (!(o.rtol >= 1e-14 && o.rtol <= 1e-2)) Reject("rtol", o.rtol, "a number in [1e-14, 1e-2]");
  if (!(o.atol > 0.0) || !std::isfinite(o.atol)) Reject("atol", o.atol, "a finite number > 0");
  if (!(o.stationary_tolerance >= 0.0 && o.stationary_tolerance < 1.0))
    Reject("stationary_tolerance", o.stationary_tolerance,
           "a number in [0, 1) (relative; 0: no stop at a stationary speed)");
  for (double s : o.stationary_speeds)
    if (!(s > 0.0) || !std::isfinite(s))
      Reject("stationary_speeds", s, "finite speeds > 0 (rad/s)");
  if (o.section_normal && (!o.section_normal->allFinite() || !(o.section_normal->norm() > 0.0)))
    Reject("section_normal", Format(*o.section_normal), "a finite non-zero vector (body axes)");
  if (o.max_steps <= 0) Reject("max_steps", o.max_steps, "a number > 0");
}

Trajectory Simulate(const AveragedEquations& eq, const AveragedState& initial,
                    const SimulationOptions& options) {
  std::vector<TrajectorySample> rows;
  Trajectory trajectory = Simulate(eq, initial, options, [&rows](const TrajectorySample& row) {
    if (rows.empty()) rows.reserve(1024);
    rows.push_back(row);
  });
  trajectory.samples = std::move(rows);
  return trajectory;
}

namespace {

// The stepping loop, for either integrator (CvodeIntegrator, ErkIntegrator): it stops at t_end,
// rows between steps come from the integrator's Interpolate.
template <typename Integrator>
Trajectory Run(Integrator& integrator, const AveragedEquations& eq, const Problem& problem,
               const OutputTimes& times, const SimulationOptions& options,
               const std::vector<double>& y0, const TrajectorySink& sink) {
  Trajectory trajectory;
  // The first row, the last row so far; every row goes to the sink.
  auto emit = [&](const TrajectorySample& row) {
    if (trajectory.row_count == 0)
      trajectory.samples = {row, row};
    else
      trajectory.samples.back() = row;
    ++trajectory.row_count;
    sink(row);
  };
  double sigma = std::atan2(y0[1], y0[0]);  // unwrapped azimuth at the last return
  emit(MakeSample(eq, 0.0, y0.data(), sigma));
  size_t next = 1;
  integrator.SetStopTime(options.t_end);
  const size_t stationary_roots = problem.StationaryRootCount();
  while (true) {
    StepResult step;
    try {
      step = integrator.Step();
    } catch (const StepBudgetError& e) {
      RejectStepBudget(options, e.Steps(), e.T(), false);
    } catch (const StepFailureError& e) {
      RejectStiffRegime(options, e);
    }
    const long steps = integrator.StepsTaken();
    if (steps >= kStepProjectionStart && steps % 1024 == 0 && step.t > 0.0 &&
        options.t_end / step.t * static_cast<double>(steps) >
            4.0 * static_cast<double>(options.max_steps))
      RejectStepBudget(options, steps, step.t, true);
    for (; next < times.Size() && times[next] <= step.t; ++next) {
      const std::vector<double> y =
          times[next] == step.t ? integrator.State() : integrator.Interpolate(times[next]);
      emit(MakeSample(eq, times[next], y.data(), sigma));
    }
    const double* y = integrator.State().data();
    sigma = ContinuedAngle(std::atan2(y[1], y[0]), sigma);
    if (step.kind == StepKind::kRoot) {
      if (options.section_normal && step.roots[stationary_roots] != 0)
        trajectory.section_crossings.push_back({step.t, Unpack(y).n});
      for (size_t i = 0; i < stationary_roots; ++i)
        if (step.roots[i] != 0) {
          trajectory.termination = Termination::kStationarySpeed;
          trajectory.stationary_speed = options.stationary_speeds[i];
        }
      if (trajectory.termination == Termination::kStationarySpeed) {
        if (trajectory.samples.back().t < step.t) emit(MakeSample(eq, step.t, y, sigma));
        trajectory.end_time = step.t;
        break;
      }
    }
    if (step.t >= options.t_end) {
      trajectory.end_time = step.t;
      break;
    }
  }
  trajectory.statistics = integrator.Statistics();
  if (trajectory.row_count == 1) trajectory.samples.pop_back();
  return trajectory;
}

}  // namespace

Trajectory Simulate(const AveragedEquations& eq, const AveragedState& initial,
                    const SimulationOptions& options, const TrajectorySink& sink) {
  ValidateSimulationOptions(options);
  ValidateInitialState(initial);
  const Problem problem(eq, options);
  const OutputTimes times(options);

  AveragedState start = initial;
  start.n.normalize();
  const std::vector<double> y0{start.K.x(), start.K.y(), start.K.z(),
                               start.n.x(), start.n.y(), start.n.z()};
  const double k_scale = start.K.norm();
  const std::vector<double> atol{options.atol * k_scale, options.atol * k_scale,
                                 options.atol * k_scale, options.atol,
                                 options.atol,           options.atol};
  auto rhs = [&problem](double, const double* y, double* ydot) { problem.Rhs(y, ydot); };
  auto roots = [&problem](double, const double* y, double* g) { problem.Roots(y, g); };
  const int root_count = problem.RootCount();

  if (options.method == IntegrationMethod::kVerner98) {
    ErkOptions erk;
    erk.rtol = options.rtol;
    erk.atol = atol;
    erk.max_steps = options.max_steps;
    ErkIntegrator integrator(rhs, 0.0, y0, erk);
    if (root_count > 0) integrator.SetRootFunctions(root_count, roots, problem.RootDirections());
    return Run(integrator, eq, problem, times, options, y0, sink);
  }
  CvodeOptions cvode;
  cvode.method = options.method;
  cvode.rtol = options.rtol;
  cvode.atol = atol;
  cvode.max_steps = options.max_steps;
  CvodeIntegrator integrator(rhs, 0.0, y0, cvode);
  if (root_count > 0) integrator.SetRootFunctions(root_count, roots, problem.RootDirections());
  if (options.method == IntegrationMethod::kBdf)
    integrator.SetProjection([](double, const double* y, double* correction, double* err) {
      Problem::Project(y, correction, err);
    });
  return Run(integrator, eq, problem, times, options, y0, sink);
}

}  // namespace gyrophase
