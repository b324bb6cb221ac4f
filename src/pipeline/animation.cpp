#include "pipeline/animation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dynamics/simulation.h"
#include "figure/compose.h"
#include "model/error.h"
#include "pipeline/scene_energy.h"
#include "pipeline/scene_problem.h"
#include "plot/spinup_figure.h"

namespace gyrophase {

AnimationView ParseAnimationView(std::string_view name) {
  if (name == "nutation") return AnimationView::kNutation;
  if (name == "drift") return AnimationView::kDrift;
  if (name == "spinup") return AnimationView::kSpinUp;
  if (name == "compare") return AnimationView::kCompare;
  throw InputError("--view " + std::string(name) +
                   ": unknown view; allowed: nutation, drift, spinup, compare");
}

const char* ToString(AnimationView view) {
  switch (view) {
    case AnimationView::kNutation:
      return "nutation";
    case AnimationView::kDrift:
      return "drift";
    case AnimationView::kSpinUp:
      return "spinup";
    case AnimationView::kCompare:
      return "compare";
  }
  return "?";
}

namespace {

std::vector<double> UniformTimes(int frames, double span) {
  std::vector<double> t(static_cast<size_t>(frames));
  for (int k = 0; k < frames; ++k)
    t[static_cast<size_t>(k)] = frames > 1 ? span * k / (frames - 1) : 0.0;
  t.back() = span;
  return t;
}

// A start point on a representative orbit: the mid-level orbit of the first family of the
// wanted class (seam first for the nutation view: the most interesting motion).
std::optional<Eigen::Vector3d> RepresentativeStart(const Energy& energy, const Portrait& p,
                                                   OrbitClass wanted) {
  for (size_t f = 0; f < p.reeb_graph.families.size(); ++f) {
    const OrbitFamily& family = p.reeb_graph.families[f];
    if (family.orbit_class != wanted) continue;
    const Orbit o = OrbitAtLevel(energy, p.equilibria, p.reeb_graph, static_cast<int>(f),
                                 0.5 * (family.U_min + family.U_max));
    return o.points.front();
  }
  return std::nullopt;
}

// A number for messages, 6 significant digits (1e+308, 2.5).
std::string Number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// The stationary speeds nearest Ω0 and the run's start (animation.h).
struct SpinUpStart {
  double omega = 0.0;                        // rad/s, Ω at t = 0
  const StationarySpeed* target = nullptr;   // the stable speed approached (none: nullptr)
  const StationarySpeed* nearest = nullptr;  // the speed nearest the start (any stability)
  double band_from = 0.0;                    // rad/s, the lower end of the band below target
};

SpinUpStart ChooseSpinUpStart(const SpinUpAnalysis& analysis, double omega0) {
  SpinUpStart start;
  start.omega = omega0;
  const StationarySpeed* near = nullptr;
  for (const StationarySpeed& s : analysis.speeds)
    if (std::abs(s.omega - omega0) <= kSpinUpStartAway * s.omega) near = &s;
  // The target: the stable speed nearest Ω0 among those Ω0 can reach (no other speed between
  // them), or when Ω0 is moved anyway, among all.
  const auto reachable = [&](const StationarySpeed& t) {
    return near ||
           std::none_of(
               analysis.speeds.begin(), analysis.speeds.end(), [&](const StationarySpeed& o) {
                 return o.omega > std::min(omega0, t.omega) && o.omega < std::max(omega0, t.omega);
               });
  };
  for (const StationarySpeed& s : analysis.speeds)
    if (s.stable && s.slope > 0 && reachable(s) &&
        (!start.target || std::abs(s.omega - omega0) < std::abs(start.target->omega - omega0)))
      start.target = &s;
  if (near && start.target) {
    for (const SpeedBand& b : analysis.bands)
      if (b.to == start.target->omega) start.band_from = b.from;
    start.omega = 0.5 * (start.band_from + start.target->omega);
  } else if (near) {
    start.omega = (1.0 + 2.0 * kSpinUpStartAway) * near->omega;
  }
  for (const StationarySpeed& s : analysis.speeds)
    if (!start.nearest ||
        std::abs(s.omega - start.omega) < std::abs(start.nearest->omega - start.omega))
      start.nearest = &s;
  return start;
}

// The departure from the unstable speed next to `target` (above it, else below), from 20 % of
// the way toward the target; nullopt when there is none.
std::optional<SpinUpStart> LeaveUnstableStart(const SpinUpAnalysis& analysis,
                                              const StationarySpeed& target) {
  const StationarySpeed* unstable = nullptr;
  for (const StationarySpeed& s : analysis.speeds)
    if (!s.stable && s.slope < 0 &&
        (!unstable || std::abs(s.omega - target.omega) < std::abs(unstable->omega - target.omega)))
      unstable = &s;
  if (!unstable) return std::nullopt;
  SpinUpStart start;
  start.nearest = unstable;
  start.omega = unstable->omega + 2.0 * kSpinUpStartAway * (target.omega - unstable->omega) /
                                      std::abs(target.omega - unstable->omega) * unstable->omega;
  return start;
}

// The default span: with a stable target, the time the model Ω' = −e²(1 − h0²) Im N1(jΩ) / I0
// takes from the start to within 5 % of the way left to the target (midpoint rule, 400
// steps), plus five time constants I0 / (e²(1 − h0²) dImN1/dΩ) at the target; without one,
// five time constants at the speed nearest the start (|dImN1/dΩ|).
double DefaultSpinUpSpan(const SpinUpAnalysis& analysis, const SpinUpStart& start,
                         const RotorParameters& rotor, double h0) {
  const double rate = rotor.unbalance * rotor.unbalance * (1.0 - h0 * h0) / rotor.mean_inertia;
  const StationarySpeed& end = start.target ? *start.target : *start.nearest;
  double span = 5.0 / (rate * std::abs(end.slope));
  if (start.target && std::abs(start.omega - end.omega) > 0.0) {
    const double stop = end.omega + 0.05 * (start.omega - end.omega);
    constexpr int kSteps = 400;
    const double step = (stop - start.omega) / kSteps;
    for (int k = 0; k < kSteps; ++k) {
      const double w = start.omega + (k + 0.5) * step;
      span += std::abs(step) / (rate * std::abs(analysis.torque.ImN1(w)));
    }
  }
  return span;
}

std::string Title(const Orbit& orbit) {
  return orbit.orbit_class == OrbitClass::kSeam ? "seam orbit (3)" : "about a centre (2)";
}

}  // namespace

Eigen::Vector3d DefaultSpinUpDirection(const Eigen::Vector3d& d) {
  const Eigen::Vector3d unit = d.normalized();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d across = z - z.dot(unit) * unit;
  if (across.norm() < 1e-6) return Eigen::Vector3d::UnitX();
  return across.normalized();
}

Animation MakeAnimation(const Scene& scene, const AnimationOptions& o) {
  if (o.fps <= 0) throw InputError("--fps " + std::to_string(o.fps) + ": allowed: fps > 0");
  if (!(o.duration_s > 0) || !std::isfinite(o.duration_s))
    throw InputError("--duration " + std::to_string(o.duration_s) + ": allowed: a duration > 0 s");
  if (o.periods && !(*o.periods > 0 && *o.periods <= kMaxPeriods))
    throw InputError("--periods " + Number(*o.periods) + ": allowed: a number in (0, " +
                     Number(kMaxPeriods) + "]");
  if (o.t_end && !(*o.t_end > 0 && *o.t_end <= kMaxSimulationTime))
    throw InputError("--t-end " + Number(*o.t_end) + ": allowed: a time in (0, " +
                     Number(kMaxSimulationTime) + "] s");
  // In double, before any conversion: fps × 1e308 is inf, not a count of frames.
  const double frames_exact = std::round(static_cast<double>(o.fps) * o.duration_s);
  if (!(frames_exact <= kMaxFrames))
    throw InputError("--fps " + std::to_string(o.fps) + " and --duration " + Number(o.duration_s) +
                     " s: " + Number(frames_exact) + " frames (fps × duration); allowed: at most " +
                     std::to_string(kMaxFrames));
  const int frames = std::max(2, static_cast<int>(frames_exact));

  Animation a;
  a.options_ = o;
  if (o.view == AnimationView::kSpinUp) {
    Scene spun = scene;
    if (!spun.spin.n) spun.spin.n = DefaultSpinUpDirection(scene.rotor.unbalance_direction);
    const SceneProblem problem = MakeSceneProblem(spun);
    a.analysis_ = problem.analysis;
    const double h0 = problem.initial.n.normalized().dot(scene.rotor.unbalance_direction);
    // The approach to the stable speed, else (when it does not fit the step budget) the
    // departure from the unstable speed next to it.
    std::vector<SpinUpStart> plans = {ChooseSpinUpStart(a.analysis_, problem.omega)};
    if (!o.t_end && plans.front().target)
      if (const auto leave = LeaveUnstableStart(a.analysis_, *plans.front().target))
        plans.push_back(*leave);
    Trajectory trajectory;
    for (size_t p = 0; p < plans.size(); ++p) {
      const SpinUpStart& start = plans[p];
      const bool last = p + 1 == plans.size();
      double span = 0.0;
      if (o.t_end) {
        span = *o.t_end;
      } else {
        if (!start.nearest || !(scene.rotor.unbalance > 0) || !(std::abs(h0) < 1.0))
          throw InputError(
              "spinup view: the scene has no stationary speed to approach or leave; "
              "give the physical span with --t-end");
        span = DefaultSpinUpSpan(a.analysis_, start, scene.rotor, h0);
      }
      if (!(span <= kMaxSimulationTime)) {
        if (!last) continue;
        throw InputError(
            "spinup view: the default span (the approach and five spin-up time "
            "constants), " +
            Number(span) + " s; allowed: at most " + Number(kMaxSimulationTime) +
            " s (give a shorter --t-end)");
      }
      AveragedState initial = problem.initial;
      initial.K *= start.omega / problem.omega;  // L = I0 Ω along the same direction
      SimulationOptions sim;
      sim.t_end = span;
      sim.dt = span / (frames - 1);
      try {
        trajectory = Simulate(problem.equations, initial, sim);
      } catch (const InputError& e) {
        if (!last) continue;
        throw InputError("spinup view over " + Number(span) + " s: " + e.what());
      }
      a.times_ = UniformTimes(frames, span);
      const StationarySpeed* reference = start.target ? start.target : start.nearest;
      if (reference) {
        a.limit_speed_ = reference->omega;
        a.limit_stable_ = reference->stable;
      }
      break;
    }
    // The rows are at k·dt and t_end: exactly the frame times.
    for (size_t k = 0; k < a.times_.size(); ++k)
      a.omegas_.push_back(
          trajectory.samples[std::min(k, trajectory.samples.size() - 1)].observed.omega);
    const auto [lo, hi] = std::minmax_element(a.omegas_.begin(), a.omegas_.end());
    a.omega_lo_ = *lo;
    a.omega_hi_ = *hi;
    if (a.limit_speed_) {  // the limit speed is on the Ω(t) panel
      a.omega_lo_ = std::min(a.omega_lo_, *a.limit_speed_);
      a.omega_hi_ = std::max(a.omega_hi_, *a.limit_speed_);
    }
    return a;
  }

  const Energy energy = EnergyFromScene(scene);
  PortraitOptions po;
  po.orbits_per_family = 0;
  a.portrait_ = TracePortrait(energy, po);
  a.rho_ = scene.spin.rho;
  std::vector<Eigen::Vector3d> starts;
  if (o.view == AnimationView::kCompare) {
    if (o.from && o.from2) {
      starts = {*o.from, *o.from2};
    } else {
      const auto centre = RepresentativeStart(energy, a.portrait_, OrbitClass::kCenter);
      const auto seam = RepresentativeStart(energy, a.portrait_, OrbitClass::kSeam);
      if (!centre || !seam)
        throw InputError(scene.source + ": the portrait has no " +
                         std::string(seam ? "centre" : "seam") +
                         " orbits to compare (the unbalance lies along a major or minor axis?); "
                         "give both start points with --from and --from2");
      starts = {*centre, *seam};
    }
  } else if (o.from) {
    starts = {*o.from};
  } else if (scene.spin.n) {
    starts = {*scene.spin.n};
  } else {
    auto start = RepresentativeStart(energy, a.portrait_, OrbitClass::kSeam);
    if (!start) start = RepresentativeStart(energy, a.portrait_, OrbitClass::kCenter);
    if (!start) throw std::logic_error("animation: a portrait without orbit families");
    starts = {*start};
  }
  double period = 0.0;
  for (const Eigen::Vector3d& start : starts) {
    DriftRun run;
    run.orbit = OrbitThrough(energy, a.portrait_.equilibria, a.portrait_.reeb_graph, start);
    run.title = Title(run.orbit);
    period = std::max(period, run.orbit.period);
    a.runs_.push_back(std::move(run));
  }
  a.times_ = UniformTimes(frames, o.periods.value_or(kDefaultPeriods) * period);
  for (size_t i = 0; i < a.runs_.size(); ++i) {
    DriftRun& run = a.runs_[i];
    try {
      run.samples = SimulateStationaryRegime(energy, starts[i], scene.spin.sigma, a.times_);
    } catch (const InputError& e) {
      throw InputError(std::string(ToString(o.view)) + " view over " +
                       Number(o.periods.value_or(kDefaultPeriods)) + " periods: " + e.what());
    }
    const auto [lo, hi] = std::minmax_element(
        run.samples.begin(), run.samples.end(),
        [](const StationarySample& x, const StationarySample& y) { return x.sigma < y.sigma; });
    run.sigma_lo = lo->sigma;
    run.sigma_hi = hi->sigma;
  }
  a.portrait_.orbits = {a.runs_.front().orbit};
  return a;
}

std::string Animation::Summary() const {
  std::ostringstream s;
  s.precision(6);
  s << ToString(options_.view) << ": " << times_.size() << " frames over " << times_.back()
    << " s of physical time";
  for (const DriftRun& run : runs_)
    s << "; " << run.title << ": period " << run.orbit.period << " s, mean sigma rate "
      << run.orbit.mean_sigma_rate << " rad/s";
  if (!omegas_.empty())
    s << "; Omega from " << omegas_.front() << " to " << omegas_.back() << " rad/s";
  if (limit_speed_)
    s << " (" << (limit_stable_ ? "approaching the stable" : "leaving the unstable") << " speed "
      << *limit_speed_ << " rad/s)";
  return s.str();
}

namespace {

plot::DriftState DriftStateAt(const DriftRun& run, double rho, const std::vector<double>& times,
                              size_t k) {
  plot::DriftState d;
  d.rho = rho;
  d.t_end = times.back();
  d.mean_rate = run.orbit.mean_sigma_rate;
  d.title = run.title;
  d.sigma0 = run.samples.front().sigma;
  d.sigma_lo = run.sigma_lo;
  d.sigma_hi = run.sigma_hi;
  for (size_t i = 0; i <= k; ++i) {
    d.times.push_back(times[i]);
    d.sigmas.push_back(run.samples[i].sigma);
  }
  return d;
}

}  // namespace

Animation Animation::WithFigureOptions(const plot::AnimationFigureOptions& figure) const {
  Animation a = *this;
  a.options_.figure = figure;
  a.static_layer_key_ = figure::NewStaticLayerKey();
  return a;
}

figure::Figure Animation::Frame(int k, const figure::FontSet& fonts) const {
  if (k < 0 || k >= FrameCount())
    throw std::out_of_range("Animation::Frame: no frame " + std::to_string(k));
  figure::Figure f = FrameFigure(static_cast<size_t>(k), fonts);
  // The builders put what does not move first (figure.h StaticLayer); the frames of this
  // animation share it, so the renderer draws it once.
  f.static_layer.key = static_layer_key_;
  return f;
}

figure::Figure Animation::FrameFigure(size_t i, const figure::FontSet& fonts) const {
  const auto& fo = options_.figure;
  switch (options_.view) {
    case AnimationView::kNutation: {
      const DriftRun& run = runs_.front();
      plot::NutationState s;
      s.portrait = &portrait_;
      s.t = times_[i];
      s.period = run.orbit.period;
      s.n = run.samples[i].n.normalized();
      const double trail_start = times_[i] - options_.trail_periods * run.orbit.period;
      const auto first =
          std::lower_bound(times_.begin(), times_.begin() + static_cast<long>(i), trail_start);
      for (auto j = static_cast<size_t>(first - times_.begin()); j <= i; ++j)
        s.trail.push_back(run.samples[j].n.normalized());
      return plot::NutationFrame(
          s, fo, nutation_portrait_.Get([&] { return plot::NutationPortrait(portrait_, fo); }));
    }
    case AnimationView::kDrift:
      return plot::DriftFigure(DriftStateAt(runs_.front(), rho_, times_, i), fo, fonts);
    case AnimationView::kCompare:
      return plot::CompareFigure(DriftStateAt(runs_[0], rho_, times_, i),
                                 DriftStateAt(runs_[1], rho_, times_, i), fo, fonts);
    case AnimationView::kSpinUp: {
      plot::AnimationFigureOptions half = fo;
      half.width_in = fo.width_in / 2.0;
      plot::SpinUpHistory h;
      h.times.assign(times_.begin(), times_.begin() + static_cast<long>(i) + 1);
      h.omegas.assign(omegas_.begin(), omegas_.begin() + static_cast<long>(i) + 1);
      h.t_end = times_.back();
      h.omega_lo = omega_lo_;
      h.omega_hi = omega_hi_;
      for (const StationarySpeed& s : analysis_.speeds) h.stationary_speeds.push_back(s.omega);
      h.limit_speed = limit_speed_;
      h.limit_stable = limit_stable_;
      half.text_scale = plot::FrameTextScale(fo);
      plot::SpinUpFigureOptions so;
      so.style = plot::ScaledText(fo.style, half.text_scale);
      so.width_in = half.width_in;
      so.height_in = fo.height_in;
      so.dpi = fo.dpi;
      so.current_omega = omegas_[i];
      // The Ω axis holds the whole run (the marker is never clipped): beyond the default range,
      // it ends at the run's largest Ω plus 5 %.
      if (omega_hi_ > plot::SpinUpOmegaRange(analysis_, so).max) so.omega_max = 1.05 * omega_hi_;
      return figure::SideBySide(
          {plot::SpinUpPanel(h, half, fonts), plot::SpinUpFigure(analysis_, so)});
    }
  }
  throw std::logic_error("Animation::Frame: unknown view");
}

}  // namespace gyrophase
