#include "plot/orbit_choice.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <vector>

#include "figure/view.h"
#include "plot/label_placement.h"

namespace gyrophase::plot {
namespace {

constexpr std::size_t kMaxSamples = 160;  // points of a curve the spacing is a median over
constexpr double kFrontShare = 0.25;      // of A's points facing the viewer: measured in front

// A curve of the family's sequence on the page: its projected points (a centre: one point) and
// whether it is a polyline to measure from.
struct PageCurve {
  std::vector<figure::PagePoint> points;
  bool polyline = false;
};

// Each point's depth is its height over the sphere's plane through the origin facing the
// camera (p·e), not the view's depth about its target (an inset's target is on the sphere).
PageCurve Project(const figure::View& view, const std::vector<figure::Point>& points,
                  bool polyline) {
  PageCurve curve{{}, polyline};
  curve.points.reserve(points.size());
  const figure::Point toward = figure::BasisOf(view.camera).toward_viewer;
  for (const figure::Point& p : points) {
    figure::PagePoint q = figure::Project(view, p);
    q.depth = p.dot(toward);
    curve.points.push_back(q);
  }
  return curve;
}

// The bound of a family at critical point `index` (-1: the circles of equilibria), on the page.
PageCurve BoundCurve(const Portrait& portrait, const figure::View& view, int index) {
  if (index < 0) {
    std::vector<figure::Point> points;
    for (const EquilibriumCircle& circle : portrait.equilibria.circles)
      for (int k = 0; k < 360; ++k)
        points.push_back(circle.Point(2.0 * std::numbers::pi * k / 360));
    return Project(view, points, true);
  }
  const Equilibrium& e = portrait.equilibria.equilibria[static_cast<std::size_t>(index)];
  if (e.type != EquilibriumType::kSaddle) return Project(view, {e.n}, false);
  std::vector<figure::Point> points;
  for (const Separatrix& s : portrait.separatrices) {
    if (s.saddle != index) continue;
    for (const SeparatrixBranch& b : s.branches)
      points.insert(points.end(), b.points.begin(), b.points.end());
  }
  if (points.empty()) return Project(view, {e.n}, false);
  return Project(view, points, true);
}

bool Faces(const figure::PagePoint& p, bool front) {
  return front ? p.depth >= 0.0 : p.depth < 0.0;
}

// The median page distance from A's points on its best-seen side to B on that side.
double Spacing(const PageCurve& a, const PageCurve& b) {
  std::size_t in_front = 0;
  for (const figure::PagePoint& p : a.points) in_front += p.depth >= 0.0;
  const bool front = in_front >= kFrontShare * static_cast<double>(a.points.size());
  bool b_has_side = false;
  for (const figure::PagePoint& p : b.points) b_has_side |= Faces(p, front);
  const auto distance = [&](const figure::PagePoint& p) {
    double best = std::numeric_limits<double>::infinity();
    if (!b.polyline || b.points.size() < 2) {
      for (const figure::PagePoint& q : b.points) best = std::min(best, PageDistance(p, q));
      return best;
    }
    for (std::size_t k = 0; k + 1 < b.points.size(); ++k) {
      const figure::PagePoint &q0 = b.points[k], &q1 = b.points[k + 1];
      if (b_has_side && !(Faces(q0, front) && Faces(q1, front))) continue;
      best = std::min(best, DistanceToSegment(p, {q0, q1}));
    }
    return best;
  };
  std::vector<double> d;
  const std::size_t stride = std::max<std::size_t>(1, a.points.size() / kMaxSamples);
  for (std::size_t k = 0; k < a.points.size(); k += stride)
    if (Faces(a.points[k], front) || a.points.size() == 1) d.push_back(distance(a.points[k]));
  if (d.empty()) return 0.0;
  // To a point (a centre): the nearest approach, the gap the reader sees between the marker and
  // its innermost orbit (a median would count the orbit's far reaches from its centre).
  if (!b.polyline) {
    const double nearest = *std::min_element(d.begin(), d.end());
    return std::isfinite(nearest) ? nearest : 0.0;
  }
  const auto mid = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
  std::nth_element(d.begin(), mid, d.end());
  return std::isfinite(*mid) ? *mid : 0.0;
}

// A point where the family is seen best: its middle orbit's point nearest the viewer, or the
// bounds' mid-way point where it has no orbit.
figure::Point WhereSeen(const Portrait& portrait, const figure::View& view,
                        const FamilyOnPage& family, const OrbitFamily& f) {
  const figure::Point toward = figure::BasisOf(view.camera).toward_viewer;
  const auto nearest = [&](const std::vector<figure::Point>& points) {
    return *std::max_element(points.begin(), points.end(),
                             [&](const figure::Point& p, const figure::Point& q) {
                               return p.dot(toward) < q.dot(toward);
                             });
  };
  if (!family.orbits.empty())
    return nearest(
        portrait.orbits[static_cast<std::size_t>(family.orbits[family.orbits.size() / 2])].points);
  // No orbit: between the two bounds, at the point of one bound nearest the other.
  std::vector<figure::Point> lower, upper;
  for (int index : {f.lower, f.upper}) {
    std::vector<figure::Point>& points = index == f.lower ? lower : upper;
    if (index < 0) {
      for (const EquilibriumCircle& c : portrait.equilibria.circles)
        for (int k = 0; k < 72; ++k) points.push_back(c.Point(2.0 * std::numbers::pi * k / 72));
      continue;
    }
    points.push_back(portrait.equilibria.equilibria[static_cast<std::size_t>(index)].n);
    for (const Separatrix& s : portrait.separatrices)
      if (s.saddle == index)
        for (const SeparatrixBranch& b : s.branches)
          points.insert(points.end(), b.points.begin(), b.points.end());
  }
  if (lower.empty() || upper.empty()) return figure::Point::UnitZ();
  // Of the lower bound's points facing the viewer most, the one nearest the upper bound.
  figure::Point best = lower.front();
  double best_score = -std::numeric_limits<double>::infinity();
  const std::size_t stride = std::max<std::size_t>(1, upper.size() / kMaxSamples);
  for (const figure::Point& p : lower) {
    double gap = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < upper.size(); k += stride)
      gap = std::min(gap, (upper[k] - p).norm());
    const double score = p.dot(toward) - 4.0 * gap;
    if (score > best_score) {
      best_score = score;
      best = p;
    }
  }
  return best.normalized();
}

}  // namespace

std::vector<FamilyOnPage> MeasureFamilies(const Portrait& portrait, const figure::View& view,
                                          int per_family) {
  const auto& families = portrait.reeb_graph.families;
  std::vector<FamilyOnPage> out(families.size());
  for (std::size_t k = 0; k < portrait.orbits.size(); ++k) {
    const int f = portrait.orbits[k].family;
    if (f >= 0 && static_cast<std::size_t>(f) < out.size())
      out[static_cast<std::size_t>(f)].orbits.push_back(static_cast<int>(k));
  }
  for (std::size_t f = 0; f < families.size(); ++f) {
    FamilyOnPage& family = out[f];
    family.family = static_cast<int>(f);
    std::sort(family.orbits.begin(), family.orbits.end(), [&](int a, int b) {
      return portrait.orbits[static_cast<std::size_t>(a)].U <
             portrait.orbits[static_cast<std::size_t>(b)].U;
    });
    std::vector<PageCurve> sequence;
    sequence.push_back(BoundCurve(portrait, view, families[f].lower));
    for (int k : family.orbits)
      sequence.push_back(Project(view, portrait.orbits[static_cast<std::size_t>(k)].points, true));
    sequence.push_back(BoundCurve(portrait, view, families[f].upper));
    // From the orbit of each pair where there is one (see the header), else from the lower bound.
    double s = 0.0;
    for (std::size_t k = 0; k + 1 < sequence.size(); ++k) {
      const bool from_next = k == 0 && sequence.size() > 2;
      s +=
          from_next ? Spacing(sequence[k + 1], sequence[k]) : Spacing(sequence[k], sequence[k + 1]);
      if (k + 2 < sequence.size()) family.position.push_back(s);
    }
    family.width_pt = s;
    family.where = WhereSeen(portrait, view, family, families[f]);
    if (per_family <= 0) {
      family.chosen = family.orbits;
      continue;
    }
    family.thin = family.width_pt < 2.0 * kMinOrbitSpacingPt;
    const int fit = static_cast<int>(std::floor(family.width_pt / kMinOrbitSpacingPt)) - 1;
    const int n = std::min({per_family, static_cast<int>(family.orbits.size()), fit});
    std::vector<double> taken;
    for (int j = 1; j <= n; ++j) {
      const double target = family.width_pt * j / (n + 1);
      int best = -1;
      for (std::size_t k = 0; k < family.orbits.size(); ++k) {
        bool clear = true;
        for (double t : taken) clear &= std::abs(family.position[k] - t) >= kMinOrbitSpacingPt;
        if (!clear) continue;
        if (best < 0 || std::abs(family.position[k] - target) <
                            std::abs(family.position[static_cast<std::size_t>(best)] - target))
          best = static_cast<int>(k);
      }
      if (best < 0) continue;
      taken.push_back(family.position[static_cast<std::size_t>(best)]);
      family.chosen.push_back(family.orbits[static_cast<std::size_t>(best)]);
    }
    std::sort(family.chosen.begin(), family.chosen.end());
  }
  return out;
}

std::vector<int> ChosenOrbits(const std::vector<FamilyOnPage>& families) {
  std::vector<int> out;
  for (const FamilyOnPage& f : families) out.insert(out.end(), f.chosen.begin(), f.chosen.end());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace gyrophase::plot
