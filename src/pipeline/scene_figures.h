#pragma once
// From a scene to a figure: the numerics a figure needs, then its builder. One function per
// figure, shared by the commands (portrait -o, spinup -o, animate --still) and by the golden
// sets of `gyrophase check` (regress/case_renderer.h), so a checked image is exactly what the
// command draws.

#include "model/scene.h"
#include "plot/portrait_figure.h"
#include "plot/spinup_figure.h"
#include "portrait/portrait.h"
#include "spinup/spinup_analysis.h"

namespace gyrophase {

// The portrait of a scene (portrait/scene_energy.h) with `options` (orbits per family, levels).
Portrait PortraitOfScene(const Scene& scene, const PortraitOptions& options);

// The spin-up analysis at the scene's (ρ, σ).
SpinUpAnalysis SpinUpOfScene(const Scene& scene);

figure::Figure PortraitFigureOfScene(const Scene& scene, const PortraitOptions& portrait,
                                     const plot::PortraitFigureOptions& options);

figure::Figure SpinUpFigureOfScene(const Scene& scene, const plot::SpinUpFigureOptions& options);

}  // namespace gyrophase
