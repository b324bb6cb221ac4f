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
  // Where each panel's page and views start.
  std::vector<double> offsets;
  std::vector<int> bases;
  double dx = 0.0;
  for (const Figure& panel : panels) {
    offsets.push_back(dx);
    bases.push_back(static_cast<int>(out.views.size()));
    for (View view : panel.views) {
      view.viewport.x += offsets.back();
      out.views.push_back(view);
    }
    dx += panel.page.WidthPt();
    out.page.width_in += panel.page.width_in;
    out.notes.insert(out.notes.end(), panel.notes.begin(), panel.notes.end());
  }
  const auto place = [&](std::size_t k, std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) {
      Item item = panels[k].items[i];
      std::visit([&](auto& it) { Place(it, offsets[k], bases[k]); }, item);
      out.items.push_back(std::move(item));
    }
  };
  // Every panel's static items first, then the rest (the panels do not overlap).
  const auto static_items = [&](std::size_t k) {
    return std::min(panels[k].static_layer.items, panels[k].items.size());
  };
  for (std::size_t k = 0; k < panels.size(); ++k) place(k, 0, static_items(k));
  out.static_layer.items = out.items.size();
  for (std::size_t k = 0; k < panels.size(); ++k) place(k, static_items(k), panels[k].items.size());
  return out;
}

}  // namespace gyrophase::figure
