#include "plot/portrait_layout.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "figure/layout_audit.h"
#include "figure/view.h"
#include "plot/label_placement.h"
#include "plot/portrait_items.h"

namespace gyrophase::plot {
namespace {

// A part of the content: the point `at` of the camera's plane at unit scale (world units), and
// a box about it in points (left, right, below, above its point, each may be negative).
struct Part {
  Eigen::Vector2d at;
  double left = 0.0, right = 0.0, below = 0.0, above = 0.0;
};

struct Placement {
  double scale = 0.0;        // points per world unit
  Eigen::Vector2d centre{};  // page point of the origin
};

std::vector<Part> ContentParts(const figure::Camera& camera, const std::array<AxisArrow, 4>& axes,
                               const std::vector<figure::Point>& equilibria,
                               const figure::FigureStyle& style, const figure::FontSet& fonts,
                               const std::optional<std::array<Eigen::Vector2d, 4>>& offsets) {
  const figure::ViewBasis basis = figure::BasisOf(camera);
  const auto plane = [&](const figure::Point& p) {
    return Eigen::Vector2d(p.dot(basis.right), p.dot(basis.up));
  };
  std::vector<Part> parts;
  const double outline = 1.0;  // half the silhouette's line, and a little
  const figure::PortraitLook& look = style.portrait;
  double marker = 0.0;  // half the largest equilibrium marker
  for (const figure::MarkerLook* m : {&look.minimum, &look.maximum, &look.saddle})
    marker = std::max(marker, 0.5 * (m->front.size_pt + m->front.edge_width_pt));
  for (const figure::Point& e : equilibria)
    parts.push_back({plane(e), marker, marker, marker, marker});
  for (int k = 0; k < 96; ++k) {
    const double a = 2.0 * M_PI * k / 96.0;
    parts.push_back({{std::cos(a), std::sin(a)}, outline, outline, outline, outline});
  }
  const double label_pt = AxisLabelPt(style);
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const AxisArrow& arrow = axes[k];
    if (arrow.end_on) continue;  // not drawn (body_axes.h)
    const Eigen::Vector2d tip = plane(arrow.length * arrow.direction);
    const Eigen::Vector2d from = plane(kAxisFrom * arrow.direction);
    const double head = 0.5 * kAxisArrowPt + 0.5;
    parts.push_back({tip, head, head, head, head});
    // The name: centred kAxisLabelGapPt beyond the tip along the projected arrow (page up for
    // an arrow seen end on), its box as drawn (PortraitTextExtent) and half a point.
    const Eigen::Vector2d along = tip - from;
    const Eigen::Vector2d dir = along.norm() > 1e-9 ? along.normalized() : Eigen::Vector2d(0, 1);
    const TextExtent name =
        PortraitTextExtent(fonts, figure::Font::kSerifItalic, arrow.name, label_pt);
    const double half_width = name.half_width_pt + 0.5;
    const double above = name.above_pt + 0.5, below = name.below_pt + 0.5;
    const Eigen::Vector2d offset = offsets ? (*offsets)[k] : Eigen::Vector2d(kAxisLabelGapPt * dir);
    parts.push_back({tip, half_width - offset.x(), half_width + offset.x(), below - offset.y(),
                     above + offset.y()});
  }
  return parts;
}

// The interval of centres along one page axis that keep every part inside [lo, hi] at `scale`;
// empty (first > second) when there is none.
std::pair<double, double> Centres(const std::vector<Part>& parts, int axis, double scale, double lo,
                                  double hi) {
  double from = -std::numeric_limits<double>::infinity();
  double to = std::numeric_limits<double>::infinity();
  for (const Part& p : parts) {
    const double before = axis == 0 ? p.left : p.below, after = axis == 0 ? p.right : p.above;
    from = std::max(from, lo - scale * p.at[axis] + before);
    to = std::min(to, hi - scale * p.at[axis] - after);
  }
  return {from, to};
}

bool Fits(const std::vector<Part>& parts, const figure::Rect& area, double scale) {
  const auto x = Centres(parts, 0, scale, area.x, area.x + area.width);
  const auto y = Centres(parts, 1, scale, area.y, area.y + area.height);
  return x.first <= x.second && y.first <= y.second;
}

// The largest placement inside `area` (shrunk by the padding), centred; scale 0 if none.
Placement Fit(const std::vector<Part>& parts, figure::Rect area) {
  area = {area.x + kPagePaddingPt, area.y + kPagePaddingPt, area.width - 2 * kPagePaddingPt,
          area.height - 2 * kPagePaddingPt};
  if (area.width <= 0.0 || area.height <= 0.0 || !Fits(parts, area, 0.0)) return {};
  double lo = 0.0, hi = std::max(area.width, area.height);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (Fits(parts, area, mid) ? lo : hi) = mid;
  }
  const auto x = Centres(parts, 0, lo, area.x, area.x + area.width);
  const auto y = Centres(parts, 1, lo, area.y, area.y + area.height);
  return {lo, {0.5 * (x.first + x.second), 0.5 * (y.first + y.second)}};
}

// The page box of everything drawn at a placement.
figure::Rect Extent(const std::vector<Part>& parts, const Placement& at) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Part& p : parts) {
    const Eigen::Vector2d q = at.centre + at.scale * p.at;
    x0 = std::min(x0, q.x() - p.left);
    x1 = std::max(x1, q.x() + p.right);
    y0 = std::min(y0, q.y() - p.below);
    y1 = std::max(y1, q.y() + p.above);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

// Whether every part, and the sphere's disc, keeps kLegendClearancePt from the box.
bool KeepsClear(const std::vector<Part>& parts, const Placement& at, const figure::Rect& box) {
  const double c = kLegendClearancePt;
  const figure::Rect r{box.x - c, box.y - c, box.width + 2 * c, box.height + 2 * c};
  if (DistanceToBox({at.centre.x(), at.centre.y(), 0.0}, r) <= at.scale) return false;
  for (const Part& p : parts) {
    const Eigen::Vector2d q = at.centre + at.scale * p.at;
    if (figure::RectsOverlap({q.x() - p.left, q.y() - p.below, p.left + p.right, p.below + p.above},
                             r))
      return false;
  }
  return true;
}

// The view of a placement, its centre on a pixel corner of the page (as a page centre is on an
// even-sized page): the sphere's silhouette then falls on the pixel grid the same way at every
// placement, symmetric about its centre.
figure::View ViewAt(const figure::Camera& camera, const Placement& at, const figure::Page& page) {
  const double pixel = 72.0 / page.dpi;
  const double cx = pixel * std::round(at.centre.x() / pixel);
  const double cy = pixel * std::round(at.centre.y() / pixel);
  const double side = 2.0 * camera.half_extent * at.scale;
  return {camera, {cx - 0.5 * side, cy - 0.5 * side, side, side}};
}

struct Candidate {
  Placement at;
  std::optional<figure::Rect> classes, markers, inset;
};

// Legends in the top corners (or stacked at the top left); the largest content that keeps
// clear of them, from the whole page's fit down to the band below them.
Candidate Top(const std::vector<Part>& parts, const figure::Page& page,
              const std::optional<figure::Rect>& classes,
              const std::optional<figure::Rect>& markers,
              const std::optional<figure::Rect>& inset) {
  const double W = page.WidthPt(), H = page.HeightPt();
  const figure::Rect whole{0.0, 0.0, W, H};
  Candidate c;
  if (classes) c.classes = LegendBox(*classes, whole, Corner::kTopLeft);
  if (markers) c.markers = LegendBox(*markers, whole, Corner::kTopRight);
  if (c.classes && c.markers && c.classes->x + c.classes->width + kLegendMarginPt > c.markers->x)
    c.markers = LegendBox(*markers, {0.0, 0.0, W, c.classes->y}, Corner::kTopLeft);
  double band = H;
  for (const auto& box : {c.classes, c.markers}) {
    if (!box) continue;
    if (box->x < 0.0 || box->y < 0.0 || box->x + box->width > W) return {};  // no room
    band = std::min(band, box->y - kLegendMarginPt);
  }
  if (inset) {
    c.inset = LegendBox(*inset, whole, Corner::kBottomRight);
    for (const auto& box : {c.classes, c.markers})
      if (box && figure::RectsOverlap(*box, *c.inset)) return {};
    if (c.inset->x < 0.0 || c.inset->y + c.inset->height > H) return {};
  }
  const auto clear = [&](const Placement& at) {
    return (!c.classes || KeepsClear(parts, at, *c.classes)) &&
           (!c.markers || KeepsClear(parts, at, *c.markers)) &&
           (!c.inset || KeepsClear(parts, at, *c.inset));
  };
  const Placement full = Fit(parts, whole);
  // The band below the legends holds a placement clear of them; with an inset the search goes on
  // down to the smallest sphere the plan would accept.
  const Placement below = c.inset ? Placement{kMinLegendScale * 0.99 * full.scale, {}}
                                  : Fit(parts, {0.0, 0.0, W, band});
  const figure::Rect padded{kPagePaddingPt, kPagePaddingPt, W - 2 * kPagePaddingPt,
                            H - 2 * kPagePaddingPt};
  // From the whole page's scale down: centred across, heights on a grid of the feasible ones,
  // nearest the middle first; the first that clears the legends wins.
  for (double scale = full.scale; scale > below.scale; scale *= 0.99) {
    const auto x = Centres(parts, 0, scale, padded.x, padded.x + padded.width);
    const auto y = Centres(parts, 1, scale, padded.y, padded.y + padded.height);
    if (x.first > x.second || y.first > y.second) continue;
    std::optional<Placement> best;
    double best_distance = std::numeric_limits<double>::infinity();
    for (int j = 0; j <= 16; ++j) {
      const Placement at{scale,
                         {0.5 * (x.first + x.second), y.first + (y.second - y.first) * j / 16.0}};
      const double distance = std::abs(j - 8.0);
      if (distance < best_distance && clear(at)) {
        best = at;
        best_distance = distance;
      }
    }
    if (best) {
      c.at = *best;
      return c;
    }
  }
  if (c.inset) return {};
  c.at = below;
  return c;
}

// Both legends in a column right of the content; the pair centred on the page.
Candidate Right(const std::vector<Part>& parts, const figure::Page& page,
                const std::optional<figure::Rect>& classes,
                const std::optional<figure::Rect>& markers,
                const std::optional<figure::Rect>& inset) {
  const double W = page.WidthPt(), H = page.HeightPt(), gap = 4.0;
  double column_width = 0.0, column_height = 0.0;
  for (const auto& box : {classes, markers, inset}) {
    if (!box) continue;
    column_width = std::max(column_width, box->width);
    column_height += box->height + (column_height > 0.0 ? gap : 0.0);
  }
  if (column_height + 2 * kLegendMarginPt > H) return {};
  Candidate c;
  c.at = Fit(parts, {0.0, 0.0, W - column_width - kLegendMarginPt, H});
  if (c.at.scale <= 0.0) return {};
  const figure::Rect extent = Extent(parts, c.at);
  const double group = extent.width + kLegendMarginPt + column_width;
  const double shift = 0.5 * (W - group) - extent.x;
  c.at.centre.x() += shift;
  const double left = extent.x + shift + extent.width + kLegendMarginPt;
  double top = std::clamp(extent.y + 0.5 * extent.height + 0.5 * column_height,
                          column_height + kLegendMarginPt, H - kLegendMarginPt);
  for (const auto& [box, out] : {std::pair{classes, &c.classes}, std::pair{markers, &c.markers},
                                 std::pair{inset, &c.inset}}) {
    if (!box) continue;
    *out = figure::Rect{left, top - box->height, box->width, box->height};
    top -= box->height + gap;
  }
  return c;
}

}  // namespace

PortraitLayout PlanPortraitLayout(const PortraitLegends& legends, const figure::Page& page,
                                  const figure::Camera& camera,
                                  const std::array<AxisArrow, 4>& axes,
                                  const std::vector<figure::Point>& equilibria,
                                  const figure::FigureStyle& style, const figure::FontSet& fonts,
                                  const std::optional<std::array<Eigen::Vector2d, 4>>& name_offsets,
                                  const std::optional<figure::Rect>& inset) {
  const std::vector<Part> parts =
      ContentParts(camera, axes, equilibria, style, fonts, name_offsets);
  const Placement alone = Fit(parts, {0.0, 0.0, page.WidthPt(), page.HeightPt()});
  PortraitLayout layout;
  layout.view = ViewAt(camera, alone, page);
  const auto size_of = [&](const std::vector<LegendEntry>& entries) -> std::optional<figure::Rect> {
    if (entries.empty()) return std::nullopt;
    return LegendSize(entries, style, fonts);
  };
  const std::optional<figure::Rect> classes = size_of(legends.classes),
                                    markers = size_of(legends.markers);
  // The better of the two placements with these boxes, if it keeps the sphere large enough.
  const auto plan = [&](const std::optional<figure::Rect>& box) -> std::optional<Candidate> {
    const Candidate top = Top(parts, page, classes, markers, box);
    const Candidate right = Right(parts, page, classes, markers, box);
    const bool use_right = right.at.scale > 0.0 && right.at.scale >= kLegendPlaceTie * top.at.scale;
    const Candidate& best = use_right ? right : top;
    if (!(best.at.scale > 0.0) || best.at.scale < kMinLegendScale * alone.scale)
      return std::nullopt;
    return best;
  };
  const auto take = [&](const Candidate& c) {
    layout.view = ViewAt(camera, c.at, page);
    layout.classes = c.classes;
    layout.markers = c.markers;
    layout.inset = c.inset;
  };
  if (inset) {
    if (const std::optional<Candidate> c = plan(inset)) {
      take(*c);
      return layout;
    }
    layout.inset_left_out = true;
  }
  if (!classes && !markers) return layout;
  if (const std::optional<Candidate> c = plan(std::nullopt))
    take(*c);
  else
    layout.left_out = true;
  return layout;
}

}  // namespace gyrophase::plot
