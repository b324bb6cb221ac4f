#include "pipeline/scene_figures.h"

#include "portrait/scene_energy.h"
#include "spinup/resolve_spin.h"

namespace gyrophase {

Portrait PortraitOfScene(const Scene& scene, const PortraitOptions& options) {
  return TracePortrait(EnergyFromScene(scene), options);
}

SpinUpAnalysis SpinUpOfScene(const Scene& scene) {
  return AnalyzeSpinUp(MakeSuspension(scene), {scene.spin.rho, scene.spin.sigma});
}

figure::Figure PortraitFigureOfScene(const Scene& scene, const PortraitOptions& portrait,
                                     const figure::PortraitFigureOptions& options) {
  return figure::PortraitFigure(PortraitOfScene(scene, portrait), options);
}

figure::Figure SpinUpFigureOfScene(const Scene& scene, const figure::SpinUpFigureOptions& options) {
  return figure::SpinUpFigure(SpinUpOfScene(scene), options);
}

}  // namespace gyrophase
