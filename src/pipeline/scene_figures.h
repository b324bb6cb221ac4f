#pragma once
// From a scene and a figure request to a figure: the numerics a figure needs, then its builder.
// Shared by the commands (portrait -o, spinup -o, animate --still) and by the golden sets of
// `gyrophase check` (regress/case_renderer.h), so a checked image is exactly what the command
// draws.

#include "figure/figure.h"
#include "figure/text_layout.h"
#include "model/scene.h"
#include "pipeline/animation.h"
#include "pipeline/figure_request.h"
#include "plot/atlas_figure.h"
#include "plot/portrait_figure.h"
#include "plot/spinup_figure.h"
#include "portrait/portrait.h"
#include "spinup/spinup_analysis.h"

namespace gyrophase {

// The portrait of a scene (pipeline/scene_energy.h) with `options` (orbits per family, levels).
Portrait PortraitOfScene(const Scene& scene, const PortraitOptions& options);

// The spin-up analysis at the scene's (ρ, σ).
SpinUpAnalysis SpinUpOfScene(const Scene& scene);

// What the request asks of each computation and builder.
// `figure`: the portrait is for a figure, which chooses its orbits by page spacing from
// plot::kFigureCandidatesPerOrbit times as many levels (PortraitFigureOptions::orbits_per_family).
PortraitOptions PortraitOptionsOf(const FigureRequest& request, bool figure = true);
plot::PortraitFigureOptions PortraitFigureOptionsOf(const FigureRequest& request);
plot::SpinUpFigureOptions SpinUpFigureOptionsOf(const FigureRequest& request);
plot::AtlasFigureOptions AtlasFigureOptionsOf(const FigureRequest& request);
AnimationOptions AnimationOptionsOf(const FigureRequest& request);

// `portrait` with only the orbits its figure draws (plot::PortraitFamiliesOnPage): what the
// portrait command reports beside the figure.
Portrait DrawnPortrait(const Portrait& portrait, const plot::PortraitFigureOptions& options);

// The figure of the request: the portrait, the spin-up figure, frame `still` of the animation
// (0 without one; CheckStill with `source`), or the demo figure.
figure::Figure SceneFigure(const Scene& scene, const FigureRequest& request,
                           const figure::FontSet& fonts, const RequestSource& source);

}  // namespace gyrophase
