#pragma once
// The spin-up figure: Im N1(jΩ) against Ω (paper §2, docs/model.md §2), from a SpinUpAnalysis.
//
// The averaged spin torque is L' = −e²(1 − h²) Im N1(jΩ), so the rotor spins up where
// Im N1 < 0 and is braked where Im N1 > 0. The plot shows
// - the curve Im N1(jΩ) (axis label "Im N₁(jΩ), N/m"), sampled uniformly on the page (in Ω or
//   in log Ω) with the stationary speeds inserted exactly, clipped to the axes;
// - the zero line;
// - the spin-up and braking bands of the analysis shaded across the plot and named in rows at
//   its top, above the curve (the y range leaves room for them; a name that does not fit its
//   band's row moves to the next row down, never over another name or the curve);
// - the stationary speeds on the zero line, stable filled, unstable (and semi-stable) hollow,
//   each labelled with its value in rad/s clear of the curve and the other labels where the
//   plot has room, and a one-row legend of the two markers above the plot.
// Torque scale: linear, or symmetric-log (plot_axes.h AxisScale::kSymLog, S(v) =
// sign(v) log10(1 + |v|/c)) so that a small lobe of Im N1 next to one 10^k times larger still
// shows its sign change. Default rule: the curve over the Ω range falls into lobes between its
// sign changes; symlog when the largest lobe's peak |Im N1| exceeds kSymLogLobeRatio times the
// smallest one's; c is the largest 1, 2 or 5 × 10^k at most a fifth of that smallest peak (the
// smallest lobe then rises to S ≥ log10 6 ≈ 0.78, well clear of the zero line). The axis label
// says "(symlog, c = …)". SpinUpFigureOptions::symlog_torque forces either scale.
// A stationary speed closer than 10 pt on the page to the Ω axis's start or to another speed
// (astatic_regulator.toml on a linear Ω axis: 1.034 rad/s of 0–300) gets a zoom: Im N1 over
// Ωs ± 0.9 × its room, on the same torque scale, with its zero line and marker, in the first
// corner of the plot that no curve, zero line or label crosses (left out when none is free).
// Range: Ω from 0 to 1.5 × the largest stationary speed, rounded up to a major tick (linear),
// or from a decade below the smallest to a decade above the largest (log), unless given
// (without stationary speeds: 0–100 rad/s, or 1–1000 rad/s on a log axis); the Im N1 range
// covers the curve over that Ω range with 8 % head room and always includes 0.
//
// Failure: InputError for an invalid Ω range (min >= max, non-finite, min <= 0 on a log axis)
// and when Im N1 vanishes identically (nothing to plot); from FontSet when the DejaVu fonts are
// missing.

#include <filesystem>
#include <optional>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "figure/text_layout.h"
#include "spinup/spinup_analysis.h"

namespace gyrophase::plot {

inline constexpr double kSpinUpHeightIn = 2.6;    // default page: 3.5 in × 2.6 in
inline constexpr double kSymLogLobeRatio = 30.0;  // largest / smallest lobe peak for symlog

struct SpinUpFigureOptions {
  figure::FigureStyle style = figure::MakeStyle(figure::StyleName::kPaper);
  double width_in = figure::kSingleColumnIn;
  double height_in = kSpinUpHeightIn;
  double dpi = figure::kDefaultDpi;
  bool log_omega = false;
  std::optional<double> omega_min;      // rad/s
  std::optional<double> omega_max;      // rad/s
  std::optional<bool> symlog_torque;    // the torque scale; default: the rule above
  int samples = 1200;                   // points of the curve
  std::optional<double> current_omega;  // rad/s: a marker on the curve (animation frames)
  // The suspension does not hold the rotor (an unstable axis, model/validity.h): the zeros of
  // Im N1 are no stationary speeds of anything, so they are drawn as hollow grey diamonds
  // named "invalid (suspension unstable)" instead of as stable and unstable speeds, and the
  // figure's notes say why.
  bool invalid_regime = false;
  std::filesystem::path font_directory = figure::kDejaVuDirectory;
};

struct OmegaRange {
  double min = 0.0;
  double max = 0.0;
};
// The Ω range the figure shows (see above), after the options' overrides.
OmegaRange SpinUpOmegaRange(const SpinUpAnalysis& analysis, const SpinUpFigureOptions& options);

struct TorqueScale {
  bool symlog = false;
  double threshold = 1.0;   // c, N/m (symlog only)
  double lobe_ratio = 1.0;  // largest / smallest lobe peak of |Im N1| over the Ω range
};
// The torque scale the figure uses (see above), after the options' override.
TorqueScale SpinUpTorqueScale(const SpinUpAnalysis& analysis, const SpinUpFigureOptions& options);

figure::Figure SpinUpFigure(const SpinUpAnalysis& analysis,
                            const SpinUpFigureOptions& options = {});

}  // namespace gyrophase::plot
