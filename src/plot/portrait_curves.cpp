#include "plot/portrait_curves.h"

#include <cstddef>
#include <numbers>
#include <utility>

namespace gyrophase::plot {
namespace {

// An orbit about a single maximum of U2 is kAboutMax, every other centre orbit kAboutMin.
CurveClass ClassOf(const Portrait& portrait, const Orbit& orbit) {
  if (orbit.orbit_class == OrbitClass::kSeam) return CurveClass::kSeam;
  const auto& eq = portrait.equilibria.equilibria;
  if (orbit.around.size() == 1 && static_cast<std::size_t>(orbit.around[0]) < eq.size() &&
      eq[static_cast<std::size_t>(orbit.around[0])].type == EquilibriumType::kMaximum) {
    return CurveClass::kAboutMax;
  }
  return CurveClass::kAboutMin;
}

}  // namespace

const figure::CurveStyle& StyleOf(const figure::PortraitLook& look, CurveClass c) {
  switch (c) {
    case CurveClass::kSeparatrix:
      return look.separatrix;
    case CurveClass::kAboutMin:
      return look.about_min;
    case CurveClass::kAboutMax:
      return look.about_max;
    case CurveClass::kSeam:
      return look.seam;
  }
  return look.seam;
}

std::vector<PortraitCurve> CurvesOf(const Portrait& portrait) {
  std::vector<int> all(portrait.orbits.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<int>(k);
  return CurvesOf(portrait, all);
}

std::vector<PortraitCurve> CurvesOf(const Portrait& portrait, const std::vector<int>& orbits) {
  std::vector<PortraitCurve> curves;
  for (int k : orbits) {
    const Orbit& orbit = portrait.orbits.at(static_cast<std::size_t>(k));
    if (orbit.points.size() < 2) continue;
    const CurveClass c = ClassOf(portrait, orbit);
    const int centre = c != CurveClass::kSeam && orbit.around.size() == 1 ? orbit.around[0] : -1;
    curves.push_back({orbit.points, true, c, orbit.family, centre});
  }
  // Each homoclinic loop / heteroclinic connection is traced twice (as the unstable branch of
  // one end and the stable branch of the other): draw the unstable (outgoing) ones.
  for (const Separatrix& separatrix : portrait.separatrices) {
    for (const SeparatrixBranch& branch : separatrix.branches) {
      if (!branch.outgoing || branch.points.size() < 2) continue;
      curves.push_back({branch.points, false, CurveClass::kSeparatrix, -1, -1});
    }
  }
  for (const EquilibriumCircle& circle : portrait.equilibria.circles) {
    PortraitCurve curve{{}, true, CurveClass::kSeparatrix, -1, -1};
    for (int k = 0; k < 360; ++k)
      curve.points.push_back(circle.Point(2.0 * std::numbers::pi * k / 360));
    curves.push_back(std::move(curve));
  }
  return curves;
}

std::vector<const PortraitCurve*> CurvesOfClass(const std::vector<PortraitCurve>& curves,
                                                CurveClass c) {
  std::vector<const PortraitCurve*> out;
  for (const PortraitCurve& curve : curves)
    if (curve.curve_class == c) out.push_back(&curve);
  return out;
}

}  // namespace gyrophase::plot
