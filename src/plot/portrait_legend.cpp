#include "plot/portrait_legend.h"

#include <algorithm>
#include <string>

namespace gyrophase::plot {
PortraitLegends PortraitLegendsOf(const std::vector<PortraitCurve>& curves,
                                  const std::vector<Equilibrium>& equilibria,
                                  const figure::PortraitLook& look, bool numbered, bool flow_arrows,
                                  bool far_side) {
  const auto has = [&](CurveClass c) {
    return std::any_of(curves.begin(), curves.end(),
                       [&](const PortraitCurve& curve) { return curve.curve_class == c; });
  };
  PortraitLegends legends;
  std::vector<LegendEntry>& classes = legends.classes;
  const auto entry = [&](const char* text, const char* number) {
    return numbered ? std::string(text) + " (" + number + ")" : std::string(text);
  };
  if (has(CurveClass::kSeparatrix))
    classes.push_back({entry("separatrix", "1"), look.separatrix.front, {}});
  const bool same_centre_style = look.about_min.front.color.r == look.about_max.front.color.r &&
                                 look.about_min.front.color.g == look.about_max.front.color.g &&
                                 look.about_min.front.color.b == look.about_max.front.color.b;
  if (same_centre_style && (has(CurveClass::kAboutMin) || has(CurveClass::kAboutMax))) {
    classes.push_back({entry("about a centre", "2"), look.about_min.front, {}});
  } else {
    if (has(CurveClass::kAboutMin))
      classes.push_back({entry("about a minimum", "2"), look.about_min.front, {}});
    if (has(CurveClass::kAboutMax))
      classes.push_back({entry("about a maximum", "2"), look.about_max.front, {}});
  }
  if (has(CurveClass::kSeam)) classes.push_back({entry("seam orbit", "3"), look.seam.front, {}});
  // What is not self-evident: the subdued look of the far side, and the arrow heads.
  if (far_side && !classes.empty() && look.about_min.behind)
    classes.push_back({"far side", look.about_min.behind, {}});

  const auto has_type = [&](EquilibriumType t) {
    return std::any_of(equilibria.begin(), equilibria.end(),
                       [&](const Equilibrium& e) { return e.type == t; });
  };
  std::vector<LegendEntry>& markers = legends.markers;
  if (has_type(EquilibriumType::kMinimum))
    markers.push_back({"minimum of U₂", {}, look.minimum.front});
  if (has_type(EquilibriumType::kMaximum))
    markers.push_back({"maximum of U₂", {}, look.maximum.front});
  if (has_type(EquilibriumType::kSaddle)) markers.push_back({"saddle", {}, look.saddle.front});
  if (flow_arrows && !curves.empty())
    markers.push_back({"direction of motion", {}, look.flow_arrow.front});
  return legends;
}

void AddPortraitLegends(figure::Figure& figure, const PortraitLegends& legends,
                        const std::optional<figure::Rect>& classes,
                        const std::optional<figure::Rect>& markers,
                        const figure::FigureStyle& style, const figure::FontSet& fonts) {
  if (classes) DrawLegend(figure, legends.classes, *classes, style, fonts);
  if (markers) DrawLegend(figure, legends.markers, *markers, style, fonts);
}

}  // namespace gyrophase::plot
