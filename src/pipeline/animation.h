#pragma once
// Animations of the nutation, the σ drift and the spin-up (the paper's conclusion — special
// nutation motions reduce the drift of an unbalanced rotor — seen moving).
//
//   Animation a = MakeAnimation(scene, options);   // all the physics, once
//   figure::Figure f = a.Frame(k, fonts);          // frame k, k = 0 .. a.FrameCount() − 1
//
// Frame k shows the state at the physical time t_k = k · span / (frames − 1): positions come
// from CVODE's dense output at uniformly spaced physical times, so markers speed up and slow
// down as the physics says (slowly near a saddle).
// - nutation, drift, compare: the stationary regime at the scene's portrait coefficients
//   (dynamics/stationary_regime.h), from [spin] n (or, without one, a representative orbit:
//   a seam orbit where the portrait has one). The span is `periods` nutation periods.
// - compare: an orbit around a centre and a seam orbit of the same scene (mid-level of the
//   first centre family and of the seam family), or the orbits through `from` and `from2`.
// - spinup: the full averaged equations (dynamics/simulation.h) from the scene's initial state,
//   moved away from the stationary speed so that the spin-up is seen:
//   * n0 = [spin] n, or without one DefaultSpinUpDirection(d): the unit vector ⊥ d nearest
//     the body axis z (h = n·d = 0: the full spin torque −e² Im N1);
//   * Ω0 = the scene's speed, unless it lies within kSpinUpStartAway (relative) of a stationary
//     speed (as `omega = "stationary"` always does): then the midpoint of the band below the
//     target, Ω0 = (Ω_below + Ωs)/2, where Ωs is the stable speed nearest the scene's speed (a
//     scene speed kept approaches only a stable speed it can reach, none between) and
//     Ω_below the stationary speed below it (or 0); without a stable speed, (1 + 2·0.1) times
//     that speed (into the band above it);
//   * the span `t_end`, default: with a stable target, the time the model
//     Ω' = −e²(1 − h0²) Im N1(jΩ)/I0 takes from Ω0 to within 5 % of the way left to Ωs plus
//     five time constants I0 / (e²(1 − h0²) dImN1/dΩ) at Ωs; without one, five time constants
//     at the speed nearest Ω0.
//   When that approach does not fit the step budget (astatic_regulator.toml: Ωs = 1.034 rad/s
//   with a time constant of 2.7e6 s) and no t_end is given, the view shows the departure from
//   the unstable speed Ωu nearest Ωs instead: from Ω0 = Ωu ± 0.2 Ωu (toward Ωs) over five time
//   constants I0 / (e²(1 − h0²)|dImN1/dΩ|) at Ωu.
//   The speed approached (or left) is drawn and labelled on the Ω(t) panel; the spin-up
//   curve's Ω axis is widened to hold the whole run, so neither end marker is clipped.
// The video lasts `duration_s` at `fps` frames per second.
//
// Bounded work: at most kMaxFrames frames (fps × duration, checked in double before any
// conversion, so --duration 1e308 is refused, not overflowed), at most kMaxPeriods nutation
// periods, a spin-up t_end of at most kMaxSimulationTime (dynamics/simulation.h), and every
// integration within its CVODE step budget (dynamics/simulation.h, stationary_regime.h).
//
// Failure: InputError for options out of range (fps <= 0, a duration or span <= 0, more than
// kMaxFrames frames or kMaxPeriods periods), a physics span beyond the step budget, a scene
// without seam orbits for compare (give from/from2), a spin-up without any stationary
// speed and no t_end.

#include <Eigen/Core>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dynamics/stationary_regime.h"
#include "model/scene.h"
#include "plot/animation_figures.h"
#include "portrait/portrait.h"
#include "spinup/spinup_analysis.h"

namespace gyrophase {

enum class AnimationView { kNutation, kDrift, kSpinUp, kCompare };
// "nutation", "drift", "spinup", "compare"; InputError otherwise.
AnimationView ParseAnimationView(std::string_view name);
const char* ToString(AnimationView view);

inline constexpr int kMaxFrames = 100000;        // about 55 min at 30 fps
inline constexpr double kMaxPeriods = 10000.0;   // nutation periods of one animation
inline constexpr double kDefaultPeriods = 2.0;   // the span when neither periods nor t_end is given
inline constexpr double kSpinUpStartAway = 0.1;  // spinup: a start this near a speed is moved

// The default n0 of the spinup view: the unit vector ⊥ d nearest the body axis z, i.e.
// (z − (z·d)d)/|z − (z·d)d| (x when d lies along z within 1e-6).
Eigen::Vector3d DefaultSpinUpDirection(const Eigen::Vector3d& d);

struct AnimationOptions {
  AnimationView view = AnimationView::kNutation;
  int fps = 30;
  double duration_s = 10.0;       // length of the video, s
  std::optional<double> periods;  // physical span in nutation periods (kDefaultPeriods)
  std::optional<double> t_end;    // spinup: physical span, s
  std::optional<Eigen::Vector3d> from, from2;  // compare (and nutation/drift: from)
  double trail_periods = 0.35;                 // nutation: trail length in periods
  plot::AnimationFigureOptions figure;
};

// One drift history: the motion from one start point.
struct DriftRun {
  Orbit orbit;                            // the portrait's orbit through the start
  std::vector<StationarySample> samples;  // at the frame times
  double sigma_lo = 0.0, sigma_hi = 0.0;  // rad, σ's range over the whole run
  std::string title;
};

class Animation {
 public:
  int FrameCount() const { return static_cast<int>(times_.size()); }
  double FrameTime(int k) const { return times_[static_cast<size_t>(k)]; }
  const AnimationOptions& Options() const { return options_; }
  // What the animation shows, e.g. the mean drift rates, for the command's summary.
  std::string Summary() const;

  // spinup: Ω at the frame times, rad/s (empty for the other views).
  const std::vector<double>& Omegas() const { return omegas_; }
  // The same animation drawn on other figure options (page size, style): the physics does not
  // depend on them. Its frames get a static-layer key of their own, so a renderer never reuses
  // a layer drawn for another page.
  Animation WithFigureOptions(const plot::AnimationFigureOptions& figure) const;

  // Throws std::out_of_range for k outside [0, FrameCount()).
  figure::Figure Frame(int k, const figure::FontSet& fonts) const;

 private:
  friend Animation MakeAnimation(const Scene& scene, const AnimationOptions& options);
  figure::Figure FrameFigure(size_t i, const figure::FontSet& fonts) const;
  AnimationOptions options_;
  std::vector<double> times_;
  Portrait portrait_;           // nutation: equilibria, separatrices, orbits = {followed orbit}
  std::vector<DriftRun> runs_;  // nutation/drift: one; compare: two
  double rho_ = 0.0;
  SpinUpAnalysis analysis_;                 // spinup
  std::vector<double> omegas_;              // spinup: Ω at the frame times
  double omega_lo_ = 0.0, omega_hi_ = 0.0;  // spinup: the Ω(t) panel's range
  std::optional<double> limit_speed_;       // spinup: the speed approached (or left), rad/s
  bool limit_stable_ = true;
  // The key of the frames' static layer (figure.h StaticLayer).
  std::uint64_t static_layer_key_ = figure::NewStaticLayerKey();
  // nutation: the figure's static layer (plot::NutationPortrait), built on the first frame
  // (thread-safe); a copy (WithFigureOptions) starts without it.
  class LazyFigure {
   public:
    LazyFigure() = default;
    LazyFigure(const LazyFigure&) {}
    LazyFigure& operator=(const LazyFigure&) {
      const std::lock_guard lock(mutex_);
      figure_.reset();
      return *this;
    }
    template <typename Make>
    const figure::Figure& Get(const Make& make) const {
      const std::lock_guard lock(mutex_);
      if (!figure_) figure_ = make();
      return *figure_;
    }

   private:
    mutable std::mutex mutex_;
    mutable std::optional<figure::Figure> figure_;
  };
  LazyFigure nutation_portrait_;
};

Animation MakeAnimation(const Scene& scene, const AnimationOptions& options);

}  // namespace gyrophase
