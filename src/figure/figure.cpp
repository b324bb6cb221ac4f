#include "figure/figure.h"

#include <atomic>
#include <cmath>
#include <sstream>
#include <type_traits>
#include <variant>

#include "model/error.h"

namespace gyrophase::figure {
namespace {

[[noreturn]] void Fail(const std::string& what, const std::string& allowed, double value) {
  std::ostringstream message;
  message << "figure: " << what << " is " << value << "; " << allowed;
  throw InputError(message.str());
}

void RequirePositive(const std::string& what, double value) {
  if (!(std::isfinite(value) && value > 0.0)) Fail(what, "it must be positive and finite", value);
}

void RequireNonNegative(const std::string& what, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) Fail(what, "it must be >= 0 and finite", value);
}

void RequireFinite(const std::string& what, const Point& p) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(p[k]))
      Fail(what + " coordinate " + std::to_string(k), "must be finite", p[k]);
  }
}

class Validator {
 public:
  explicit Validator(const Figure& figure) : figure_(figure) {}

  void Check(std::size_t index, const Polyline& line) {
    const std::string name = Name(index, "polyline");
    Frame(name, line.view);
    for (const Point& p : line.points) RequireFinite(name + " point", p);
    CheckStroke(name + " stroke", line.stroke);
    if (line.behind) CheckStroke(name + " behind stroke", *line.behind);
  }
  void Check(std::size_t index, const MarkerSet& markers) {
    const std::string name = Name(index, "marker set");
    Frame(name, markers.view);
    for (const Point& p : markers.positions) RequireFinite(name + " position", p);
    if (!markers.directions.empty() && markers.directions.size() != markers.positions.size()) {
      Fail(name + " direction count", "it must be 0 or the number of positions",
           static_cast<double>(markers.directions.size()));
    }
    CheckMarker(name, markers.style);
    if (markers.behind) CheckMarker(name + " behind", *markers.behind);
  }
  void Check(std::size_t index, const Text& text) {
    const std::string name = Name(index, "text");
    Frame(name, text.view);
    RequireFinite(name + " anchor", text.anchor);
    RequirePositive(name + " size_pt", text.size_pt);
  }
  void Check(std::size_t index, const Sphere& sphere) {
    const std::string name = Name(index, "sphere");
    View(name, sphere.view);
    RequireFinite(name + " center", sphere.center);
    RequirePositive(name + " radius", sphere.radius);
    if (sphere.outline) CheckStroke(name + " outline", *sphere.outline);
  }
  void Check(std::size_t index, const Mesh& mesh) {
    const std::string name = Name(index, "mesh");
    View(name, mesh.view);
    if (mesh.normals.size() != mesh.positions.size()) {
      Fail(name + " normal count", "it must equal the number of positions",
           static_cast<double>(mesh.normals.size()));
    }
    for (const Point& p : mesh.positions) RequireFinite(name + " position", p);
    for (const auto& triangle : mesh.triangles) {
      for (std::uint32_t vertex : triangle) {
        if (vertex >= mesh.positions.size()) {
          Fail(name + " triangle index", "it must be < the number of positions", vertex);
        }
      }
    }
  }

 private:
  static std::string Name(std::size_t index, const char* kind) {
    return "item " + std::to_string(index) + " (" + kind + ")";
  }
  void Frame(const std::string& name, int view) {
    if (view != kPageFrame) View(name, view);
  }
  void View(const std::string& name, int view) {
    if (view < 0 || static_cast<std::size_t>(view) >= figure_.views.size()) {
      Fail(name + " view index",
           "it must name one of the " + std::to_string(figure_.views.size()) +
               " views (or -1, the page frame, for 2D items)",
           view);
    }
  }
  static void CheckStroke(const std::string& name, const Stroke& stroke) {
    RequireNonNegative(name + " width_pt", stroke.width_pt);
    if (stroke.dash_pt.size() % 2 != 0) {
      Fail(name + " dash pattern length", "it must be even (on, off, ...)",
           static_cast<double>(stroke.dash_pt.size()));
    }
    if (stroke.dash_pt.size() > kMaxDashEntries) {
      Fail(name + " dash pattern length", "it must be at most 8 (on, off, ...)",
           static_cast<double>(stroke.dash_pt.size()));
    }
    for (double length : stroke.dash_pt) RequirePositive(name + " dash length", length);
  }
  static void CheckMarker(const std::string& name, const MarkerStyle& style) {
    RequireNonNegative(name + " size_pt", style.size_pt);
    RequireNonNegative(name + " edge_width_pt", style.edge_width_pt);
  }

  const Figure& figure_;
};

}  // namespace

void ValidateFigure(const Figure& figure) {
  RequirePositive("page width_in", figure.page.width_in);
  RequirePositive("page height_in", figure.page.height_in);
  RequirePositive("page dpi", figure.page.dpi);
  for (std::size_t v = 0; v < figure.views.size(); ++v) {
    const View& view = figure.views[v];
    const std::string name = "view " + std::to_string(v);
    RequirePositive(name + " viewport width", view.viewport.width);
    RequirePositive(name + " viewport height", view.viewport.height);
    RequirePositive(name + " camera half_extent", view.camera.half_extent);
    RequireFinite(name + " camera target", view.camera.target);
  }
  Validator validator(figure);
  for (std::size_t i = 0; i < figure.items.size(); ++i) {
    std::visit([&](const auto& item) { validator.Check(i, item); }, figure.items[i]);
  }
  const StaticLayer& layer = figure.static_layer;
  if (layer.key == 0) return;
  if (layer.items > figure.items.size()) {
    throw InputError("figure: the static layer has " + std::to_string(layer.items) +
                     " items, the figure " + std::to_string(figure.items.size()));
  }
  for (std::size_t i = layer.items; i < figure.items.size(); ++i) {
    const Item& item = figure.items[i];
    if (std::holds_alternative<Sphere>(item) || std::holds_alternative<Mesh>(item)) {
      throw InputError("figure: item " + std::to_string(i) +
                       " after the static layer is a sphere or mesh (allowed: lines, markers, "
                       "text)");
    }
  }
}

std::uint64_t NewStaticLayerKey() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1);
}

bool AllColoursGrey(const Figure& figure) {
  const auto grey = [](const Rgba& c) { return c.r == c.g && c.g == c.b; };
  const auto grey_stroke = [&](const std::optional<Stroke>& s) { return !s || grey(s->color); };
  const auto grey_marker = [&](const MarkerStyle& m) { return grey(m.fill) && grey(m.edge); };
  if (!grey(figure.page.background)) return false;
  for (const Item& item : figure.items) {
    const bool ok = std::visit(
        [&](const auto& it) {
          using T = std::decay_t<decltype(it)>;
          if constexpr (std::is_same_v<T, Polyline>) {
            return grey(it.stroke.color) && grey_stroke(it.behind);
          } else if constexpr (std::is_same_v<T, MarkerSet>) {
            return grey_marker(it.style) && (!it.behind || grey_marker(*it.behind));
          } else if constexpr (std::is_same_v<T, Text>) {
            return grey(it.color);
          } else if constexpr (std::is_same_v<T, Sphere>) {
            return grey(it.fill) && grey_stroke(it.outline);
          } else {
            return grey(it.fill);
          }
        },
        item);
    if (!ok) return false;
  }
  return true;
}

}  // namespace gyrophase::figure
