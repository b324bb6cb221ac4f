#pragma once
// The frames of gyrophase's animations, as figure descriptions (numerics-free: every number
// drawn was computed by the dynamics and portrait modules). A frame and the still image of the
// same state are the same Figure, so they have the same pixels.
//
// - NutationFigure (body frame): the portrait's sphere, equilibria and separatrices with the
//   orbit that n(t) follows, a marker at n(t) with a fading trail of its recent positions, and
//   the time in seconds and in nutation periods.
// - DriftFigure (suspension frame): the axes ξ1, ξ2, ξ3 (ξ3 up), the cone of half-angle ρ that
//   the kinetic moment sweeps, the direction l(t) = (sinρ cosσ, sinρ sinσ, cosρ) with the trace
//   of its tip, and an inset σ(t) that grows as the animation runs; the mean drift rate.
//   The inset draws the mean drift σ(0) + mean_rate·t as a dashed reference line.
// - CompareFigure: two drift panels side by side (e.g. an orbit around a centre and a seam
//   orbit of the same scene) with their mean drift rates on one shared σ axis (the union of
//   both runs' ranges and reference lines): the drift reduction at a glance.
// Layout from the frame: text sizes are the style's times FrameTextScale (the frame against
// the default 6.4 × 3.6 in), titles shrink further to fit their panel's width, and tick density
// follows the space (plot_axes.h FittedTicks). Markers at the end of a history are not clipped.
// - SpinUpPanel: Ω(t) approaching the stationary speed (the left panel of the spin-up view;
//   the right one is the spin-up figure with a marker, figure/spinup_figure.h).

#include <optional>
#include <string>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "figure/text_layout.h"
#include "portrait/portrait.h"

namespace gyrophase::plot {

struct AnimationFigureOptions {
  figure::FigureStyle style = figure::MakeStyle(figure::StyleName::kColor);
  double width_in = 1280.0 / 200.0;  // 1280 × 720 px at 200 dpi
  double height_in = 720.0 / 200.0;
  double dpi = 200.0;
  double azimuth_deg = 35.0;  // camera of the 3D views
  double elevation_deg = 22.0;
  double text_scale = 0.0;  // the text sizes' factor; 0: FrameTextScale(*this)
};

// clamp(min(width_in / 6.4, height_in / 3.6), 0.6, 1.5): text scales with the frame (the
// default 1280 × 720 px at 200 dpi is 1), within what stays readable and proportionate.
double FrameTextScale(const AnimationFigureOptions& options);
// The style with its text sizes times `scale`.
figure::FigureStyle ScaledText(figure::FigureStyle style, double scale);

struct NutationState {
  // Equilibria and separatrices of the portrait, and in `orbits` the orbit n(t) follows.
  const Portrait* portrait = nullptr;
  std::vector<figure::Point> trail;          // past positions of n, oldest first, ending at n
  figure::Point n = figure::Point::UnitZ();  // now
  double t = 0.0;                            // s
  double period = 0.0;                       // s, the nutation period of the orbit (0: not shown)
};

// The portrait builder lays out its own text (portrait_figure.h), so no FontSet is needed.
figure::Figure NutationFigure(const NutationState& state, const AnimationFigureOptions& options);
// The same in two steps, so that an animation builds the part that does not move once:
// NutationPortrait is the figure's static layer (the portrait, state.portrait, alone; its
// static_layer.items set); NutationFrame appends the trail, marker and clock of `state` to a
// copy of it. NutationFigure(s, o) == NutationFrame(s, o, NutationPortrait(s.portrait, o)).
figure::Figure NutationPortrait(const Portrait& portrait, const AnimationFigureOptions& options);
figure::Figure NutationFrame(const NutationState& state, const AnimationFigureOptions& options,
                             const figure::Figure& portrait);

struct DriftState {
  double rho = 0.0;            // rad, polar angle of L from ξ3 (constant in the regime)
  std::vector<double> times;   // s, samples so far, ascending; the last is now
  std::vector<double> sigmas;  // rad, continuous, one per time
  double t_end = 1.0;          // s, the inset's time range [0, t_end]
  double sigma0 = 0.0;         // rad, σ(0): the mean-drift line σ0 + mean_rate·t starts there
  double sigma_lo = 0.0;       // rad, the inset's σ range (over the whole run)
  double sigma_hi = 1.0;
  double mean_rate = 0.0;  // rad/s, −(Mge/L)⟨h⟩ over a nutation period
  std::string title;
};

figure::Figure DriftFigure(const DriftState& state, const AnimationFigureOptions& options,
                           const figure::FontSet& fonts);

// Two DriftFigures, each on half the page width, on one σ axis (see above).
// The σ range a drift inset covers: [sigma_lo, sigma_hi] and the mean-drift line's ends.
std::pair<double, double> DriftSigmaRange(const DriftState& state);

figure::Figure CompareFigure(const DriftState& left, const DriftState& right,
                             const AnimationFigureOptions& options, const figure::FontSet& fonts);

struct SpinUpHistory {
  std::vector<double> times;   // s, so far
  std::vector<double> omegas;  // rad/s
  double t_end = 1.0;          // s
  double omega_lo = 0.0;       // rad/s, the panel's range
  double omega_hi = 1.0;
  std::vector<double> stationary_speeds;  // rad/s, drawn as dashed lines in range
  std::optional<double> limit_speed;      // rad/s, the speed approached (or left): labelled
  bool limit_stable = true;               // "limit … (stable)", else "… rad/s (unstable)"
};

// Ω(t) on a page of `options`' size.
figure::Figure SpinUpPanel(const SpinUpHistory& history, const AnimationFigureOptions& options,
                           const figure::FontSet& fonts);

}  // namespace gyrophase::plot
