#include "figure/compose.h"

#include <algorithm>
#include <stdexcept>

namespace gyrophase::figure {
namespace {

// Moving one item of a panel whose page starts at dx points and whose views start at index
// `base` in the composed figure.
void Place(Polyline& line, double dx, int base) {
  if (line.view == kPageFrame)
    for (Point& p : line.points) p.x() += dx;
  else
    line.view += base;
  if (line.clip) line.clip->x += dx;
}

void Place(MarkerSet& markers, double dx, int base) {
  if (markers.view == kPageFrame)
    for (Point& p : markers.positions) p.x() += dx;
  else
    markers.view += base;
  if (markers.clip) markers.clip->x += dx;
}

void Place(Text& text, double dx, int base) {
  if (text.view == kPageFrame)
    text.anchor.x() += dx;
  else
    text.view += base;
}

void Place(Sphere& sphere, double, int base) { sphere.view += base; }
void Place(Mesh& mesh, double, int base) { mesh.view += base; }

}  // namespace

Figure SideBySide(const std::vector<Figure>& panels) {
  Figure out;
  if (panels.empty()) return out;
  out.page = panels.front().page;
  out.page.width_in = 0.0;
  out.page.height_in = 0.0;
  for (const Figure& panel : panels) {
    if (panel.page.dpi != out.page.dpi)
      throw std::invalid_argument("SideBySide: panels must share one dpi");
    out.page.height_in = std::max(out.page.height_in, panel.page.height_in);
  }
  double dx = 0.0;
  for (const Figure& panel : panels) {
    const int base = static_cast<int>(out.views.size());
    for (View view : panel.views) {
      view.viewport.x += dx;
      out.views.push_back(view);
    }
    for (Item item : panel.items) {
      std::visit([&](auto& it) { Place(it, dx, base); }, item);
      out.items.push_back(std::move(item));
    }
    dx += panel.page.WidthPt();
    out.page.width_in += panel.page.width_in;
  }
  return out;
}

}  // namespace gyrophase::figure
