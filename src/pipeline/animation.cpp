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

std::string Title(const Orbit& orbit) {
  return orbit.orbit_class == OrbitClass::kSeam ? "seam orbit (3)" : "about a centre (2)";
}

}  // namespace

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
    const SceneProblem problem = MakeSceneProblem(scene);
    a.analysis_ = problem.analysis;
    double span = 0.0;
    if (o.t_end) {
      span = *o.t_end;
    } else {
      const StationarySpeed* nearest = nullptr;
      for (const StationarySpeed& s : a.analysis_.speeds)
        if (s.stable && s.slope > 0 &&
            (!nearest ||
             std::abs(s.omega - problem.omega) < std::abs(nearest->omega - problem.omega)))
          nearest = &s;
      if (!nearest || !(scene.rotor.unbalance > 0))
        throw InputError(
            "spinup view: the scene has no stable stationary speed to approach; "
            "give the physical span with --t-end");
      const double e2 = scene.rotor.unbalance * scene.rotor.unbalance;
      span = 5.0 * scene.rotor.mean_inertia / (e2 * nearest->slope);
    }
    a.times_ = UniformTimes(frames, span);
    if (!(span <= kMaxSimulationTime))
      throw InputError("spinup view: the span of five spin-up time constants, " + Number(span) +
                       " s; allowed: at most " + Number(kMaxSimulationTime) +
                       " s (give a shorter --t-end)");
    SimulationOptions sim;
    sim.t_end = span;
    sim.dt = span / (frames - 1);
    Trajectory trajectory;
    try {
      trajectory = Simulate(problem.equations, problem.initial, sim);
    } catch (const InputError& e) {
      throw InputError("spinup view over " + Number(span) + " s: " + e.what());
    }
    // The rows are at k·dt and t_end: exactly the frame times.
    for (size_t k = 0; k < a.times_.size(); ++k)
      a.omegas_.push_back(
          trajectory.samples[std::min(k, trajectory.samples.size() - 1)].observed.omega);
    const auto [lo, hi] = std::minmax_element(a.omegas_.begin(), a.omegas_.end());
    a.omega_lo_ = *lo;
    a.omega_hi_ = *hi;
    // Show the stable speed being approached when it lies near the run's range.
    for (const StationarySpeed& s : a.analysis_.speeds)
      if (s.stable && std::abs(s.omega - a.omegas_.back()) < 10.0 * (*hi - *lo) + 1e-9 * s.omega) {
        a.omega_lo_ = std::min(a.omega_lo_, s.omega);
        a.omega_hi_ = std::max(a.omega_hi_, s.omega);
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
  d.sigma_lo = run.sigma_lo;
  d.sigma_hi = run.sigma_hi;
  for (size_t i = 0; i <= k; ++i) {
    d.times.push_back(times[i]);
    d.sigmas.push_back(run.samples[i].sigma);
  }
  return d;
}

}  // namespace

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
      return plot::NutationFigure(s, fo);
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
      plot::SpinUpFigureOptions so;
      so.style = fo.style;
      so.width_in = half.width_in;
      so.height_in = fo.height_in;
      so.dpi = fo.dpi;
      so.current_omega = omegas_[i];
      return figure::SideBySide(
          {plot::SpinUpPanel(h, half, fonts), plot::SpinUpFigure(analysis_, so)});
    }
  }
  throw std::logic_error("Animation::Frame: unknown view");
}

}  // namespace gyrophase
