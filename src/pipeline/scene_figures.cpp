#include "pipeline/scene_figures.h"

#include "figure/demo_figure.h"
#include "model/error.h"
#include "pipeline/scene_energy.h"
#include "pipeline/scene_suspension.h"
#include "pipeline/scene_validity.h"

namespace gyrophase {

Portrait PortraitOfScene(const Scene& scene, const PortraitOptions& options) {
  return TracePortrait(EnergyFromScene(scene), options);
}

SpinUpAnalysis SpinUpOfScene(const Scene& scene) {
  return AnalyzeSpinUp(MakeSuspension(scene), {scene.spin.rho, scene.spin.sigma});
}

namespace {

// The page of the request, on a builder's options (they share these four fields).
template <typename Options>
Options WithPage(const FigureRequest& request, Options options) {
  options.style = figure::MakeStyle(request.style);
  options.width_in = request.width_in;
  options.height_in = request.height_in;
  options.dpi = request.dpi;
  return options;
}

}  // namespace

PortraitOptions PortraitOptionsOf(const FigureRequest& request, bool figure) {
  PortraitOptions options;
  // Candidates for the figure's choice by page spacing (PortraitFigureOptionsOf).
  options.orbits_per_family = request.orbits * (figure ? plot::kFigureCandidatesPerOrbit : 1);
  options.levels = request.levels;
  return options;
}

plot::PortraitFigureOptions PortraitFigureOptionsOf(const FigureRequest& request) {
  plot::PortraitFigureOptions options = WithPage(request, plot::PortraitFigureOptions{});
  options.azimuth_deg = request.azimuth_deg;
  options.elevation_deg = request.elevation_deg;
  options.legend = request.legend;
  options.class_labels = request.class_labels;
  options.orbits_per_family = request.levels.empty() ? request.orbits : 0;
  options.projection = request.projection;
  return options;
}

Portrait DrawnPortrait(const Portrait& portrait, const plot::PortraitFigureOptions& options) {
  Portrait drawn = portrait;
  drawn.orbits.clear();
  for (int k : plot::ChosenOrbits(plot::PortraitFamiliesOnPage(portrait, options)))
    drawn.orbits.push_back(portrait.orbits[static_cast<std::size_t>(k)]);
  return drawn;
}

plot::AtlasFigureOptions AtlasFigureOptionsOf(const FigureRequest& request) {
  return WithPage(request, plot::AtlasFigureOptions{});
}

plot::SpinUpFigureOptions SpinUpFigureOptionsOf(const FigureRequest& request) {
  plot::SpinUpFigureOptions options = WithPage(request, plot::SpinUpFigureOptions{});
  options.log_omega = request.log_omega;
  options.omega_min = request.omega_min;
  options.omega_max = request.omega_max;
  options.symlog_torque = request.symlog_torque;
  return options;
}

AnimationOptions AnimationOptionsOf(const FigureRequest& request) {
  AnimationOptions options;
  options.view = request.view;
  options.fps = request.fps;
  options.duration_s = request.duration_s;
  options.periods = request.periods;
  options.t_end = request.t_end;
  options.from = request.from;
  options.from2 = request.from2;
  options.figure = WithPage(request, plot::AnimationFigureOptions{});
  options.figure.azimuth_deg = request.azimuth_deg;
  options.figure.elevation_deg = request.elevation_deg;
  return options;
}

figure::Figure SceneFigure(const Scene& scene, const FigureRequest& request,
                           const figure::FontSet& fonts, const RequestSource& source) {
  switch (request.command) {
    case FigureCommand::kPortrait:
      return plot::PortraitFigure(PortraitOfScene(scene, PortraitOptionsOf(request)),
                                  PortraitFigureOptionsOf(request));
    case FigureCommand::kSpinUp: {
      plot::SpinUpFigureOptions options = SpinUpFigureOptionsOf(request);
      options.invalid_regime = !ValidityOfScene(scene, ValidityScope::kRotor).SuspensionHolds();
      return plot::SpinUpFigure(SpinUpOfScene(scene), options);
    }
    case FigureCommand::kAnimate: {
      const Animation animation = MakeAnimation(scene, AnimationOptionsOf(request));
      CheckStill(request, animation.FrameCount(), source);
      return animation.Frame(request.still.value_or(0), fonts);
    }
    case FigureCommand::kDemo:
      return figure::DemoFigure(request.width_in, request.height_in, request.dpi);
    case FigureCommand::kSweep:
      throw InputError(
          "the atlas of a sweep is not a figure of one scene; allowed: gyrophase "
          "sweep --plot FILE");
  }
  return {};
}

}  // namespace gyrophase
