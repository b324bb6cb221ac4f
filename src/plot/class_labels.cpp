#include "plot/class_labels.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "figure/view.h"
#include "plot/label_placement.h"
#include "plot/portrait_items.h"

namespace gyrophase::plot {
namespace {

std::vector<const PortraitCurve*> MiddleFirst(const std::vector<const PortraitCurve*>& curves) {
  std::vector<const PortraitCurve*> out;
  for (std::size_t i : MiddleFirstOrder(curves.size())) out.push_back(curves[i]);
  return out;
}

// Labels of separatrices keep off the saddle ends of the loop.
std::size_t EndsToSkip(const PortraitCurve& curve) {
  return curve.closed ? 0 : curve.points.size() / 8;
}

// Depth of the front-most point of a separatrix loop clear of `avoid` (−inf: none).
double FrontDepth(const figure::View& view, const PortraitCurve& curve,
                  const std::vector<figure::Point>& avoid) {
  const int i =
      FrontPointAwayFrom(view, curve.points, avoid, kLabelClearancePt, curve.points.size() / 8);
  return i < 0 ? -std::numeric_limits<double>::infinity()
               : figure::Project(view, curve.points[static_cast<std::size_t>(i)]).depth;
}

// The orbits of the centre families, the family whose centre faces the viewer most first,
// each family middle orbit first.
std::vector<const PortraitCurve*> CentreCandidates(const figure::View& view,
                                                   const std::vector<PortraitCurve>& curves,
                                                   const std::vector<figure::Point>& equilibria) {
  std::vector<std::pair<double, int>> families;  // (−depth of the centre, family)
  for (const PortraitCurve& curve : curves) {
    if (curve.curve_class == CurveClass::kSeparatrix || curve.curve_class == CurveClass::kSeam ||
        curve.centre < 0) {
      continue;
    }
    const double depth =
        figure::Project(view, equilibria[static_cast<std::size_t>(curve.centre)]).depth;
    if (std::none_of(families.begin(), families.end(),
                     [&](const auto& f) { return f.second == curve.family; })) {
      families.push_back({-depth, curve.family});
    }
  }
  std::sort(families.begin(), families.end());
  std::vector<const PortraitCurve*> out;
  for (const auto& family : families) {
    std::vector<const PortraitCurve*> members;
    for (const PortraitCurve& curve : curves)
      if (curve.family == family.second) members.push_back(&curve);
    for (const PortraitCurve* curve : MiddleFirst(members)) out.push_back(curve);
  }
  return out;
}

}  // namespace

std::vector<std::size_t> MiddleFirstOrder(std::size_t n) {
  std::vector<std::size_t> out;
  const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(n), mid = count / 2;
  for (std::ptrdiff_t k = 0; static_cast<std::ptrdiff_t>(out.size()) < count; ++k) {
    const std::ptrdiff_t i = mid + (k % 2 == 0 ? k / 2 : -(k + 1) / 2);
    if (i >= 0 && i < count) out.push_back(static_cast<std::size_t>(i));
  }
  return out;
}

std::vector<ClassLabel> PlaceClassLabels(const figure::View& view,
                                         const std::vector<PortraitCurve>& curves,
                                         const std::vector<figure::Point>& equilibria,
                                         const std::vector<figure::Point>& avoid) {
  std::vector<ClassLabel> labels;
  std::vector<figure::Point> placed;
  const auto place = [&](const char* digit, const std::vector<const PortraitCurve*>& candidates) {
    for (const PortraitCurve* curve : candidates) {
      const int i = FrontPointAwayFrom(view, curve->points, avoid, kLabelClearancePt,
                                       EndsToSkip(*curve), placed, kClassLabelSeparationPt);
      if (i < 0) continue;
      const figure::Point& at = curve->points[static_cast<std::size_t>(i)];
      if (figure::Project(view, at).depth <= 0.0) continue;
      labels.push_back({digit, at});
      placed.push_back(at);
      return;
    }
  };
  std::vector<const PortraitCurve*> loops = CurvesOfClass(curves, CurveClass::kSeparatrix);
  std::stable_sort(loops.begin(), loops.end(), [&](const PortraitCurve* a, const PortraitCurve* b) {
    return FrontDepth(view, *a, avoid) > FrontDepth(view, *b, avoid);
  });
  place("1", loops);
  place("2", CentreCandidates(view, curves, equilibria));
  place("3", MiddleFirst(CurvesOfClass(curves, CurveClass::kSeam)));
  return labels;
}

void AddClassLabels(figure::Figure& figure, const std::vector<ClassLabel>& labels,
                    const figure::FigureStyle& style) {
  for (const ClassLabel& label : labels) {
    figure.items.emplace_back(LabelDisc(label.at, kSphereView, style.background));
    figure.items.emplace_back(
        PortraitText(label.digit, label.at, style.text.number_pt, style.ink, figure::Font::kSerif));
  }
}

}  // namespace gyrophase::plot
