#include "dynamics/validation.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <sstream>
#include <string>

#include "dynamics/simulation.h"
#include "model/error.h"
#include "model/option_check.h"

namespace gyrophase {
namespace {

// The row times: settle plus the output times of Simulate over the span (dynamics/simulation.h),
// so that the averaged run's rows fall on them exactly.
std::vector<double> RowTimes(double settle, double t_end, double dt) {
  SimulationOptions span;
  span.t_end = t_end - settle;
  span.dt = dt;
  const OutputTimes times(span);
  std::vector<double> out;
  out.reserve(times.Size());
  for (std::size_t k = 0; k < times.Size(); ++k) out.push_back(settle + times[k]);
  return out;
}

std::string Seconds(double t) {
  std::ostringstream out;
  out.precision(10);
  out << t << " s";
  return out.str();
}

struct Sample {
  double t = 0.0;
  SlowState slow;
};

SlowObservation Observe(const Eigen::Vector3d& K, const Eigen::Vector3d& n) {
  SlowObservation o;
  o.L = K.norm();
  o.rho = std::atan2(std::hypot(K.x(), K.y()), K.z());
  o.sigma = std::atan2(K.y(), K.x());
  o.n = n.normalized();
  return o;
}

}  // namespace

void ValidateValidationOptions(const ValidationOptions& o) {
  constexpr const char* kOptions = "ValidationOptions";
  RequireOption(std::isfinite(o.t_end) && o.t_end > 0.0 && o.t_end <= kMaxSimulationTime, kOptions,
                "t_end", o.t_end, "a time in (0, 1e9] s after the settle time");
  if (o.settle)
    RequireOption(std::isfinite(*o.settle) && *o.settle >= 0.0, kOptions, "settle", *o.settle,
                  "a time >= 0 s (at least half a window)");
  RequireOption(o.window >= kMinWindow && o.window <= 64, kOptions, "window", o.window,
                "3..64 spin periods (below 3 the degree-8 fit of the slow part cannot tell it "
                "from the spin's harmonics: its condition number passes 300)");
  if (o.dt)
    RequireOption(std::isfinite(*o.dt) && *o.dt > 0.0, kOptions, "dt", *o.dt, "a time > 0 s");
  RequireOption(std::isfinite(o.spin_phase), kOptions, "spin_phase", o.spin_phase,
                "a finite angle, rad");
  RequireOption(o.rtol >= 1e-13 && o.rtol <= 1e-4, kOptions, "rtol", o.rtol, "1e-13 .. 1e-4");
  RequireOption(o.max_steps > 0, kOptions, "max_steps", o.max_steps, "a positive step count");
  RequireOption(o.samples_per_period >= 8 && o.samples_per_period <= 1024, kOptions,
                "samples_per_period", o.samples_per_period, "8..1024");
  const int columns = o.estimator.degree + 1 + 2 * o.estimator.harmonics;
  RequireOption(o.estimator.degree >= 0 && o.estimator.harmonics >= 0 &&
                    columns <= o.window * o.samples_per_period / 2,
                kOptions, "samples_per_period", o.samples_per_period,
                "enough samples per window (window × samples_per_period) for twice the fit's " +
                    std::to_string(columns) + " coefficients");
}

ValidationResult Validate(const FullRotorEquations& full, const AveragedEquations& averaged,
                          const SlowState& initial, const ValidationOptions& o) {
  ValidateValidationOptions(o);
  ValidationResult r;
  const double L0 = initial.K.norm();
  constexpr const char* kOptions = "ValidationOptions";
  if (!(L0 > 0.0))
    throw InputError("validation: the initial kinetic moment L = " + std::to_string(L0) +
                     "; allowed: L > 0");
  const RotorParameters& rotor = full.Rotor();
  const double omega0 = L0 / rotor.mean_inertia;
  r.spin_period = 2.0 * std::numbers::pi / omega0;
  const double half = 0.5 * o.window * r.spin_period;
  if (o.settle)
    RequireOption(*o.settle >= half, kOptions, "settle", *o.settle,
                  "at least half a window, " + Seconds(half) + " (window spin periods)");
  else
    RequireOption(full.SlowestDecay() > 0.0, kOptions, "settle", "the default",
                  "a settle time given explicitly: the suspension's slowest pole does not decay "
                  "(decay rate " +
                      std::to_string(full.SlowestDecay()) + " 1/s), so its transient never dies");
  r.settle = o.settle.value_or(std::max(half, kSettleDecays / full.SlowestDecay()));
  RequireOption(o.t_end > r.settle, kOptions, "t_end", o.t_end,
                "a time after the settle time " + Seconds(r.settle));
  const double dt = o.dt.value_or((o.t_end - r.settle) / 200.0);
  RequireOption(
      (o.t_end - r.settle) / dt <= static_cast<double>(kMaxValidationRows), kOptions, "dt", dt,
      "at most " + std::to_string(kMaxValidationRows) + " rows over [settle, t_end], dt >= " +
          Seconds((o.t_end - r.settle) / static_cast<double>(kMaxValidationRows)));
  const std::vector<double> times = RowTimes(r.settle, o.t_end, dt);

  r.method =
      o.method.value_or(full.FastestPole() <= kAdamsPoleRatio * omega0 ? IntegrationMethod::kAdams
                                                                       : IntegrationMethod::kBdf);
  const std::vector<double> y0 = full.InitialState(initial, o.spin_phase);
  CvodeOptions co;
  co.method = r.method;
  co.rtol = o.rtol;
  co.max_steps = o.max_steps;
  co.atol.resize(y0.size());
  for (std::size_t k = 0; k < y0.size(); ++k)
    co.atol[k] = o.rtol * (k < 3 ? L0 : k < 7 ? 1.0 : std::abs(y0[k]) + rotor.unbalance);
  CvodeIntegrator cvode([&](double, const double* y, double* ydot) { full.Rates(y, ydot); }, 0.0,
                        y0, co);
  const double sample_dt = r.spin_period / o.samples_per_period;
  const double first_sample = r.settle - half;
  cvode.SetStopTime(o.t_end + half + 2.0 * sample_dt);

  std::deque<Sample> samples;
  long next_sample = 0;
  std::size_t row = 0;
  // σ of K, continued at every CVODE step (a step turns K by far less than π), so that a row's
  // σ is continued against the motion itself, however far apart the rows are.
  double step_sigma = std::atan2(initial.K.y(), initial.K.x());
  const Eigen::Vector3d inverse_inertia = rotor.inertia.cwiseInverse();
  while (row < times.size()) {
    CvodeIntegrator::StepResult step;
    try {
      step = cvode.Step();
    } catch (const StepBudgetError& e) {
      std::ostringstream msg;
      msg << "the un-averaged rotor spent its step budget of " << o.max_steps
          << " CVODE steps at t = " << e.T() << " s of " << o.t_end
          << " s; allowed: a shorter --t-end or a larger step "
          << "budget (the spin's period is " << r.spin_period << " s)";
      throw InputError(msg.str());
    }
    {
      const std::vector<double>& y = cvode.State();
      step_sigma = ContinuedAngle(std::atan2(y[1], y[0]), step_sigma);
    }
    for (;;) {
      const double ts = first_sample + static_cast<double>(next_sample) * sample_dt;
      if (ts > step.t) break;
      const std::vector<double> y = cvode.Interpolate(ts);
      samples.push_back({ts, full.Slow(y.data())});
      ++next_sample;
    }
    while (row < times.size() && !samples.empty() &&
           samples.back().t >= times[row] + half - 1e-9 * sample_dt) {
      const double tc = times[row];
      std::vector<double> t;
      std::vector<const Sample*> in_window;
      for (const Sample& s : samples)
        if (std::abs(s.t - tc) <= half + 1e-9 * sample_dt) in_window.push_back(&s);
      Eigen::MatrixXd values(static_cast<Eigen::Index>(in_window.size()), 6);
      const Sample* centre = in_window.front();
      for (std::size_t k = 0; k < in_window.size(); ++k) {
        t.push_back(in_window[k]->t);
        values.row(static_cast<Eigen::Index>(k)) << in_window[k]->slow.K.transpose(),
            in_window[k]->slow.n.transpose();
        if (std::abs(in_window[k]->t - tc) < std::abs(centre->t - tc)) centre = in_window[k];
      }
      // The spin about L: ω·l = L nᵀJ⁻¹n.
      const double omega_f =
          centre->slow.K.norm() * centre->slow.n.dot(inverse_inertia.cwiseProduct(centre->slow.n));
      const Eigen::VectorXd slow = SlowEstimate(t, values, tc, omega_f, o.estimator);
      ValidationRow out;
      out.t = tc;
      out.full = Observe(slow.head<3>(), slow.tail<3>());
      out.full.sigma = ContinuedAngle(out.full.sigma, step_sigma);
      r.rows.push_back(out);
      ++row;
      if (row < times.size()) {
        // Only the samples of the next window are kept or made.
        const double keep_from = times[row] - half - 1e-9 * sample_dt;
        while (!samples.empty() && samples.front().t < keep_from) samples.pop_front();
        next_sample = std::max(
            next_sample, static_cast<long>(std::ceil((keep_from - first_sample) / sample_dt)));
      }
    }
  }
  r.full_statistics = cvode.Statistics();

  // The averaged equations from the un-averaged slow state at t = settle.
  AveragedState start;
  const ValidationRow& first = r.rows.front();
  start.K = first.full.L * Eigen::Vector3d(std::sin(first.full.rho) * std::cos(first.full.sigma),
                                           std::sin(first.full.rho) * std::sin(first.full.sigma),
                                           std::cos(first.full.rho));
  start.n = first.full.n;
  SimulationOptions so;
  so.t_end = o.t_end - r.settle;
  so.dt = dt;
  const Trajectory trajectory = Simulate(averaged, start, so);
  r.averaged_statistics = trajectory.statistics;
  if (trajectory.samples.size() != r.rows.size())
    throw std::logic_error("validation: the averaged run has " +
                           std::to_string(trajectory.samples.size()) + " rows, the un-averaged " +
                           std::to_string(r.rows.size()));
  const double sigma_shift = first.full.sigma - trajectory.samples.front().observed.sigma;
  for (std::size_t k = 0; k < r.rows.size(); ++k) {
    const TrajectorySample& s = trajectory.samples[k];
    SlowObservation& a = r.rows[k].averaged;
    a.L = s.observed.L;
    a.rho = s.observed.rho;
    a.sigma = s.observed.sigma + sigma_shift;
    a.n = s.state.n.normalized();
    const SlowObservation& f = r.rows[k].full;
    r.max_rel_error_L = std::max(r.max_rel_error_L, std::abs(f.L - a.L) / a.L);
    r.max_error_rho = std::max(r.max_error_rho, std::abs(f.rho - a.rho));
    r.max_error_sigma = std::max(r.max_error_sigma, std::abs(f.sigma - a.sigma));
    r.max_error_n = std::max(r.max_error_n, std::atan2(f.n.cross(a.n).norm(), f.n.dot(a.n)));
  }
  const auto changes = [&](auto member) {
    ModelChanges c;
    const SlowObservation& begin = r.rows.front().*member;
    const SlowObservation& end = r.rows.back().*member;
    c.delta_L = end.L - begin.L;
    c.delta_rho = end.rho - begin.rho;
    c.delta_sigma = end.sigma - begin.sigma;
    return c;
  };
  r.full = changes(&ValidationRow::full);
  r.averaged = changes(&ValidationRow::averaged);
  return r;
}

}  // namespace gyrophase
