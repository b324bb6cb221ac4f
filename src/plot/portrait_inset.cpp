#include "plot/portrait_inset.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <sstream>
#include <utility>

#include "figure/view.h"
#include "plot/plot_axes.h"
#include "plot/portrait_items.h"

namespace gyrophase::plot {
namespace {

constexpr double kCaptionGapPt = 2.0;  // between the box and its caption
constexpr int kInsetOrbitsCap = 3;     // orbits per family the magnification is chosen for

figure::Camera Opposite(figure::Camera camera) {
  camera.azimuth_deg += 180.0;
  camera.elevation_deg = -camera.elevation_deg;
  return camera;
}

std::string Caption(double magnification) {
  std::ostringstream out;
  out << "\u00d7" << std::lround(magnification);
  return out.str();
}

figure::Rect Square(const figure::Rect& box) {
  return {box.x, box.y + box.height - box.width, box.width, box.width};
}

// The runs of a polyline whose segments pass within `angle` of `centre` (unit sphere; the
// chord's nearest approach, so that a segment longer than the cap still counts), as open
// polylines.
std::vector<std::vector<figure::Point>> RunsNear(const std::vector<figure::Point>& points,
                                                 bool closed, const figure::Point& centre,
                                                 double angle) {
  const double reach = 2.0 * std::sin(0.5 * angle);  // chord length of `angle`
  const auto near = [&](const figure::Point& a, const figure::Point& b) {
    const figure::Point ab = b - a;
    const double t = ab.squaredNorm() > 0.0
                         ? std::clamp((centre - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0)
                         : 0.0;
    return (a + t * ab - centre).norm() <= reach;
  };
  std::vector<std::vector<figure::Point>> runs;
  std::vector<figure::Point> run;
  const std::size_t n = points.size();
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t k = 0; k < segments; ++k) {
    const figure::Point &a = points[k], &b = points[(k + 1) % n];
    if (near(a, b)) {
      if (run.empty()) run.push_back(a);
      run.push_back(b);
    } else if (!run.empty()) {
      runs.push_back(std::move(run));
      run.clear();
    }
  }
  if (!run.empty()) runs.push_back(std::move(run));
  return runs;
}

}  // namespace

double InsetSide(const figure::Page& page) {
  return std::max(54.0, 0.25 * std::min(page.WidthPt(), page.HeightPt()));
}

figure::Rect InsetSize(const figure::Page& page, const figure::FigureStyle& style,
                       const figure::FontSet& fonts) {
  const double side = InsetSide(page);
  const figure::GlyphRun run = fonts.Layout(figure::Font::kSans, Caption(100));
  const double caption =
      (run.metrics.ascender - run.metrics.descender) * style.text.tick_label_pt + kCaptionGapPt;
  return {0.0, 0.0, side, side + caption};
}

std::optional<InsetPlan> PlanInset(const std::vector<FamilyOnPage>& families,
                                   const figure::View& main, int per_family, double box_side_pt) {
  const FamilyOnPage* first = nullptr;
  for (const FamilyOnPage& f : families)
    if (f.thin) {
      first = &f;
      break;
    }
  if (!first || !(first->width_pt > 0.0)) return std::nullopt;
  InsetPlan plan;
  const int n = std::clamp(per_family, 1, kInsetOrbitsCap);
  plan.magnification = (n + 1) * kMinOrbitSpacingPt / first->width_pt;
  if (plan.magnification > kMaxInsetMagnification) return std::nullopt;
  plan.centre = first->where.normalized();
  // Several thin families on the same side: centred on them all where the box still holds one
  // orbit of the thinnest of them at the magnification that takes them all in.
  const figure::Point toward = figure::BasisOf(main.camera).toward_viewer;
  const bool side = plan.centre.dot(toward) >= 0.0;
  figure::Point sum = figure::Point::Zero();
  double thinnest = first->width_pt;
  for (const FamilyOnPage& f : families)
    if (f.thin && f.width_pt > 0.0 && (f.where.dot(toward) >= 0.0) == side) {
      sum += f.where;
      thinnest = std::min(thinnest, f.width_pt);
    }
  if (sum.norm() > 0.0) {
    const figure::Point middle = sum.normalized();
    double spread = 0.0;  // page points from the middle to the farthest family point
    const double s = figure::PointsPerWorldUnit(main);
    for (const FamilyOnPage& f : families)
      if (f.thin && f.width_pt > 0.0 && (f.where.dot(toward) >= 0.0) == side)
        spread = std::max(spread, s * (f.where - middle).norm());
    const double all_in = 0.5 * box_side_pt / (1.25 * std::max(spread, 1e-9));
    if (all_in * thinnest >= 2.0 * kMinOrbitSpacingPt) {
      plan.centre = middle;
      plan.magnification = std::min(plan.magnification, all_in);
    }
  }
  plan.far_side = plan.centre.dot(toward) < 0.0;
  // The families whose point falls inside the box.
  const figure::Rect square{0.0, 0.0, box_side_pt, box_side_pt};
  const figure::View view = InsetView(plan, main, square);
  for (const FamilyOnPage& f : families) {
    if (!f.thin) continue;
    const figure::PagePoint p = figure::Project(view, f.where);
    if (f.where.dot(plan.centre) > 0.0 && p.x_pt >= 0.0 && p.x_pt <= box_side_pt && p.y_pt >= 0.0 &&
        p.y_pt <= box_side_pt)
      plan.families.push_back(f.family);
  }
  return plan;
}

std::vector<figure::Point> InsetMark(const InsetPlan& plan, const figure::View& main,
                                     const figure::Rect& box) {
  const figure::View view = InsetView(plan, main, box);
  const double half =
      std::max(view.camera.half_extent, kMinInsetMarkPt / figure::PointsPerWorldUnit(main));
  const figure::ViewBasis basis = figure::BasisOf(view.camera);
  std::vector<figure::Point> square;
  constexpr int kPerSide = 24;  // points per side, so that the square follows the sphere
  const double corners[5][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < kPerSide; ++k) {
      const double t = static_cast<double>(k) / kPerSide;
      const double x = corners[side][0] + t * (corners[side + 1][0] - corners[side][0]);
      const double y = corners[side][1] + t * (corners[side + 1][1] - corners[side][1]);
      square.push_back((plan.centre + half * (x * basis.right + y * basis.up)).normalized());
    }
  }
  return square;
}

figure::View InsetView(const InsetPlan& plan, const figure::View& main, const figure::Rect& box) {
  const figure::Rect square = Square(box);
  figure::Camera camera = plan.far_side ? Opposite(main.camera) : main.camera;
  camera.target = plan.centre;
  camera.half_extent = square.width / (2.0 * figure::PointsPerWorldUnit(main) * plan.magnification);
  return {camera, square};
}

std::vector<int> AddInset(figure::Figure& figure, const InsetPlan& plan, const figure::Rect& box,
                          const Portrait& portrait, const std::vector<int>& drawn, int per_family,
                          const figure::FigureStyle& style) {
  const figure::PortraitLook& look = style.portrait;
  const figure::View& main = figure.views[kSphereView];
  const figure::View view = InsetView(plan, main, box);
  figure.views.resize(std::max<std::size_t>(figure.views.size(), kInsetView + 1));
  figure.views[kInsetView] = view;
  const figure::Rect square = Square(box);

  const double cap = std::sqrt(2.0) * view.camera.half_extent;
  const figure::Point c = plan.centre;
  // The box: the sphere's fill, the curves, the equilibria, the frame, the caption.
  AddFilledRect(figure, square, look.sphere_fill);
  const std::vector<FamilyOnPage> measured = MeasureFamilies(portrait, view, per_family);
  std::vector<int> orbits = drawn;
  for (int f : plan.families) {
    const std::vector<int>& chosen = measured[static_cast<std::size_t>(f)].chosen;
    orbits.insert(orbits.end(), chosen.begin(), chosen.end());
  }
  std::sort(orbits.begin(), orbits.end());
  orbits.erase(std::unique(orbits.begin(), orbits.end()), orbits.end());
  const std::vector<PortraitCurve> curves = CurvesOf(portrait, orbits);
  const double reach = kInsetCapFactor * cap;
  for (CurveClass k : kCurveDrawingOrder) {
    for (std::size_t i = 0; i < curves.size(); ++i) {
      if (curves[i].curve_class != k) continue;
      for (std::vector<figure::Point>& run :
           RunsNear(curves[i].points, curves[i].closed, c, reach)) {
        figure::Polyline line;
        line.points = std::move(run);
        line.view = kInsetView;
        line.stroke = StyleOf(look, k).front;
        line.clip = square;
        line.id = "inset " + PortraitCurveId(i);
        figure.items.emplace_back(std::move(line));
      }
    }
  }
  for (const figure::MarkerLook* m : {&look.minimum, &look.maximum, &look.saddle}) {
    figure::MarkerSet set;
    set.view = kInsetView;
    set.style = m->front;
    set.clip = square;
    for (const Equilibrium& e : portrait.equilibria.equilibria) {
      const figure::MarkerLook* wanted = e.type == EquilibriumType::kSaddle    ? &look.saddle
                                         : e.type == EquilibriumType::kMinimum ? &look.minimum
                                                                               : &look.maximum;
      if (wanted == m && e.n.dot(c) >= std::cos(reach)) set.positions.push_back(e.n);
    }
    if (!set.positions.empty()) figure.items.emplace_back(std::move(set));
  }
  figure::Polyline frame;
  frame.points = {{square.x, square.y, 0.0},
                  {square.x + square.width, square.y, 0.0},
                  {square.x + square.width, square.y + square.height, 0.0},
                  {square.x, square.y + square.height, 0.0}};
  frame.closed = true;
  frame.stroke = look.body_axis.front;
  frame.id = "inset frame";
  figure.items.emplace_back(std::move(frame));
  figure::Text caption;
  caption.utf8 = Caption(plan.magnification);
  caption.anchor = {square.x + 0.5 * square.width, square.y - kCaptionGapPt, 0.0};
  caption.size_pt = style.text.tick_label_pt;
  caption.color = style.ink;
  caption.halign = figure::HAlign::kCenter;
  caption.valign = figure::VAlign::kTop;
  caption.font = figure::Font::kSans;
  figure.items.emplace_back(std::move(caption));
  return plan.families;
}

}  // namespace gyrophase::plot
