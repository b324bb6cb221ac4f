#include "plot/label_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "figure/layout_audit.h"

namespace gyrophase::plot {

std::vector<figure::PagePoint> DensePagePoints(const figure::View& view,
                                               const std::vector<figure::Point>& drawn) {
  std::vector<figure::PagePoint> out;
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    const figure::PagePoint p = figure::Project(view, drawn[i]);
    out.push_back(p);
    if (i == 0) continue;
    const figure::PagePoint q = figure::Project(view, drawn[i - 1]);
    const double step = PageDistance(p, q);
    if (step > 20.0) continue;  // not one curve's step (the next curve, a marker)
    for (int k = 1; k < static_cast<int>(std::ceil(step)); ++k) {
      const double t = k / std::ceil(step);
      out.push_back({q.x_pt + t * (p.x_pt - q.x_pt), q.y_pt + t * (p.y_pt - q.y_pt), 0.0});
    }
  }
  return out;
}

double PageDistance(const figure::PagePoint& p, const figure::PagePoint& q) {
  return std::hypot(p.x_pt - q.x_pt, p.y_pt - q.y_pt);
}

double DistanceToSegment(const figure::PagePoint& p, const PageSegment& s) {
  const double vx = s.b.x_pt - s.a.x_pt, vy = s.b.y_pt - s.a.y_pt;
  const double length2 = vx * vx + vy * vy;
  const double t =
      length2 > 0.0
          ? std::clamp(((p.x_pt - s.a.x_pt) * vx + (p.y_pt - s.a.y_pt) * vy) / length2, 0.0, 1.0)
          : 0.0;
  return std::hypot(p.x_pt - s.a.x_pt - t * vx, p.y_pt - s.a.y_pt - t * vy);
}

double DistanceToBox(const figure::PagePoint& p, const figure::Rect& box) {
  const double nx = std::clamp(p.x_pt, box.x, box.x + box.width);
  const double ny = std::clamp(p.y_pt, box.y, box.y + box.height);
  return std::hypot(nx - p.x_pt, ny - p.y_pt);
}

int FrontPointAwayFrom(const figure::View& view, const std::vector<figure::Point>& points,
                       const std::vector<figure::Point>& avoid, double clearance, std::size_t skip,
                       const std::vector<figure::Point>& far_from, double separation) {
  const auto keeps = [&](const figure::Point& p, const std::vector<figure::Point>& others,
                         double distance) {
    return std::all_of(others.begin(), others.end(), [&](const figure::Point& a) {
      return PageDistance(figure::Project(view, p), figure::Project(view, a)) >= distance;
    });
  };
  int best = -1;
  double best_depth = -std::numeric_limits<double>::infinity();
  for (std::size_t i = skip; i + skip < points.size(); ++i) {
    const double depth = figure::Project(view, points[i]).depth;
    if (depth <= best_depth) continue;
    if (keeps(points[i], avoid, clearance) && keeps(points[i], far_from, separation)) {
      best = static_cast<int>(i);
      best_depth = depth;
    }
  }
  return best;
}

figure::PagePoint LabelAtTip(const PageSegment& arrow, const std::vector<PageSegment>& others,
                             const std::vector<figure::PagePoint>& placed, double gap_pt,
                             double separation_pt, const LabelSurroundings* surroundings) {
  double dx = arrow.b.x_pt - arrow.a.x_pt, dy = arrow.b.y_pt - arrow.a.y_pt;
  const double norm = std::hypot(dx, dy);
  if (norm > 1e-9) {
    dx /= norm;
    dy /= norm;
  } else {
    dx = 0.0;
    dy = 1.0;
  }
  const double g = gap_pt;
  const figure::PagePoint& tip = arrow.b;
  const figure::PagePoint candidates[] = {{tip.x_pt + g * dx, tip.y_pt + g * dy, 0.0},
                                          {tip.x_pt - g * dy, tip.y_pt + g * dx, 0.0},
                                          {tip.x_pt + g * dy, tip.y_pt - g * dx, 0.0}};
  const auto clearance = [&](const figure::PagePoint& c) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const figure::PagePoint& p : placed) nearest = std::min(nearest, PageDistance(c, p));
    for (const PageSegment& s : others) nearest = std::min(nearest, DistanceToSegment(c, s));
    return nearest;
  };
  if (surroundings) {
    const LabelSurroundings& around = *surroundings;
    const figure::Rect& area = around.area;
    std::optional<figure::PagePoint> best;
    int best_covered = std::numeric_limits<int>::max();
    // Beyond the tip first, then round it; farther out only where nearer places are covered.
    for (double gap : {g, 1.6 * g, 2.2 * g}) {
      for (int turn : {0, 25, -25, 50, -50, 75, -75, 100, -100, 125, -125, 150, -150, 175, -175}) {
        const double a = turn * M_PI / 180.0;
        const double ux = dx * std::cos(a) - dy * std::sin(a);
        const double uy = dx * std::sin(a) + dy * std::cos(a);
        const figure::PagePoint c{tip.x_pt + gap * ux, tip.y_pt + gap * uy, 0.0};
        if (clearance(c) < separation_pt) continue;
        const figure::Rect box = around.extent.At(c.x_pt, c.y_pt);
        // Nor on an earlier label (taken at this label's extent: the names are single letters).
        if (std::any_of(placed.begin(), placed.end(), [&](const figure::PagePoint& p) {
              return figure::RectsOverlap(box, around.extent.At(p.x_pt, p.y_pt));
            }))
          continue;
        if (box.x < area.x || box.x + box.width > area.x + area.width || box.y < area.y ||
            box.y + box.height > area.y + area.height)
          continue;
        const figure::Rect grown = around.extent.At(c.x_pt, c.y_pt, 1.0);
        int covered = 0;
        for (const figure::PagePoint& p : around.drawn)
          covered += p.x_pt >= grown.x && p.x_pt <= grown.x + grown.width && p.y_pt >= grown.y &&
                     p.y_pt <= grown.y + grown.height;
        if (covered < best_covered) {
          best = c;
          best_covered = covered;
        }
      }
      if (best && best_covered == 0) break;
    }
    if (best) return *best;
  }
  if (clearance(candidates[0]) >= separation_pt) return candidates[0];
  return clearance(candidates[1]) >= clearance(candidates[2]) ? candidates[1] : candidates[2];
}

}  // namespace gyrophase::plot
