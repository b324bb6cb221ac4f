#include "plot/class_labels.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <utility>

#include "figure/layout_audit.h"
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

// The other curves' steps on the page (their far sides too: drawn subdued, still visible).
struct PageStep {
  double x0, y0, x1, y1;
};

std::vector<std::vector<PageStep>> StepsOf(const figure::View& view,
                                           const std::vector<PortraitCurve>& curves) {
  std::vector<std::vector<PageStep>> steps(curves.size());
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const std::vector<figure::Point>& p = curves[c].points;
    for (std::size_t i = 1; i < p.size(); ++i) {
      const figure::PagePoint a = figure::Project(view, p[i - 1]), b = figure::Project(view, p[i]);
      steps[c].push_back({a.x_pt, a.y_pt, b.x_pt, b.y_pt});
    }
  }
  return steps;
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
                                         const std::vector<figure::Point>& avoid,
                                         const TextExtent& box,
                                         const std::vector<figure::Rect>& texts) {
  std::vector<ClassLabel> labels;
  std::vector<figure::Point> placed;
  const std::vector<std::vector<PageStep>> steps = StepsOf(view, curves);
  // The label's box at `at`, grown by kLabelRoomPt.
  const auto box_at = [&](const figure::Point& at) {
    const figure::PagePoint c = figure::Project(view, at);
    return box.At(c.x_pt, c.y_pt, kLabelRoomPt);
  };
  const auto meets_text = [&](const figure::Point& at) {
    const figure::Rect b = box_at(at);
    return std::any_of(texts.begin(), texts.end(),
                       [&](const figure::Rect& r) { return figure::RectsOverlap(b, r); });
  };
  // The other curves' steps that cross the label's box at `at`.
  const auto crossings = [&](std::size_t own, const figure::Point& at) {
    const figure::Rect b = box_at(at);
    int n = 0;
    for (std::size_t k = 0; k < steps.size(); ++k)
      if (k != own)
        for (const PageStep& s : steps[k])
          n += figure::SegmentCrossesRect(s.x0, s.y0, s.x1, s.y1, b);
    return n;
  };
  const auto place = [&](const char* digit, const std::vector<const PortraitCurve*>& candidates) {
    std::optional<ClassLabel> fallback;
    int fallback_crossings = std::numeric_limits<int>::max();
    for (const PortraitCurve* curve : candidates) {
      const std::size_t own = static_cast<std::size_t>(curve - curves.data());
      // The near-side points that keep clear of `avoid` and of the labels placed, front-most
      // first; the first whose box no other curve crosses wins.
      std::vector<std::pair<double, std::size_t>> order;
      const std::size_t skip = EndsToSkip(*curve);
      for (std::size_t i = skip; i + skip < curve->points.size(); ++i) {
        const figure::Point& p = curve->points[i];
        const double depth = figure::Project(view, p).depth;
        if (depth <= 0.0) continue;
        const int ok = FrontPointAwayFrom(view, {p}, avoid, kLabelClearancePt, 0, placed,
                                          kClassLabelSeparationPt);
        if (ok == 0 && !meets_text(p)) order.push_back({-depth, i});
      }
      std::sort(order.begin(), order.end());
      for (const auto& [minus_depth, i] : order) {
        const int n = crossings(own, curve->points[i]);
        if (n < fallback_crossings) {
          fallback = ClassLabel{digit, curve->points[i], own};
          fallback_crossings = n;
        }
        if (n == 0) break;
      }
      if (fallback_crossings == 0) break;
    }
    // Only a place that no other curve crosses: a label over a curve it does not name would
    // read as that curve's (the legend then drops the number, portrait_figure.cpp).
    if (fallback && fallback_crossings == 0) {
      labels.push_back(*fallback);
      placed.push_back(fallback->at);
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
    figure::Text text =
        PortraitText(label.digit, label.at, style.text.number_pt, style.ink, figure::Font::kSerif);
    text.names = PortraitCurveId(label.curve);
    figure.items.emplace_back(std::move(text));
  }
}

}  // namespace gyrophase::plot
