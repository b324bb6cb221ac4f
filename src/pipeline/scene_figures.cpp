#include "pipeline/scene_figures.h"

#include "pipeline/scene_energy.h"
#include "pipeline/scene_suspension.h"

namespace gyrophase {

Portrait PortraitOfScene(const Scene& scene, const PortraitOptions& options) {
  return TracePortrait(EnergyFromScene(scene), options);
}

SpinUpAnalysis SpinUpOfScene(const Scene& scene) {
  return AnalyzeSpinUp(MakeSuspension(scene), {scene.spin.rho, scene.spin.sigma});
}

figure::Figure PortraitFigureOfScene(const Scene& scene, const PortraitOptions& portrait,
                                     const plot::PortraitFigureOptions& options) {
  return plot::PortraitFigure(PortraitOfScene(scene, portrait), options);
}

figure::Figure SpinUpFigureOfScene(const Scene& scene, const plot::SpinUpFigureOptions& options) {
  return plot::SpinUpFigure(SpinUpOfScene(scene), options);
}

}  // namespace gyrophase
