#include "plot/portrait_items.h"

#include <string>
#include <utility>

namespace gyrophase::plot {

figure::Polyline PortraitLine(std::vector<figure::Point> points, bool closed,
                              const figure::CurveStyle& style) {
  figure::Polyline line;
  line.points = std::move(points);
  line.view = kSphereView;
  line.closed = closed;
  line.stroke = style.front;
  line.behind = style.behind;
  return line;
}

std::string PortraitCurveId(std::size_t index) { return "curve " + std::to_string(index); }

TextExtent PortraitTextExtent(const figure::FontSet& fonts, figure::Font font,
                              const std::string& utf8, double size_pt) {
  const figure::GlyphRun run = fonts.Layout(font, utf8);
  const double middle = 0.5 * run.metrics.cap_height;
  return {0.5 * run.advance_em * size_pt, (run.metrics.ascender - middle) * size_pt,
          (middle - run.metrics.descender) * size_pt};
}

figure::Text PortraitText(std::string utf8, const figure::Point& anchor, double size_pt,
                          figure::Rgba color, figure::Font font) {
  figure::Text text;
  text.utf8 = std::move(utf8);
  text.anchor = anchor;
  text.view = kSphereView;
  text.size_pt = size_pt;
  text.color = color;
  text.halign = figure::HAlign::kCenter;
  text.valign = figure::VAlign::kMiddle;
  text.font = font;
  return text;
}

figure::MarkerSet PortraitMarkers(const figure::MarkerLook& look) {
  figure::MarkerSet set;
  set.view = kSphereView;
  set.style = look.front;
  set.behind = look.behind;
  return set;
}

figure::MarkerSet LabelDisc(const figure::Point& at, int view, figure::Rgba background) {
  figure::MarkerSet disc;
  disc.view = view;
  disc.positions = {at};
  disc.style = {figure::MarkerShape::kCircle, kLabelDiscPt, background, background, 0.0};
  return disc;
}

}  // namespace gyrophase::plot
