#include "figure/demo_figure.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace gyrophase::figure {

std::vector<Point> CircleOnUnitSphere(const Eigen::Vector3d& axis, double angle, int samples) {
  const Eigen::Vector3d a = axis.normalized();
  const Eigen::Vector3d helper =
      std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = a.cross(helper).normalized(), v = a.cross(u);
  std::vector<Point> points;
  for (int k = 0; k < samples; ++k) {
    const double t = 2.0 * std::numbers::pi * k / samples;
    points.push_back(std::cos(angle) * a + std::sin(angle) * (std::cos(t) * u + std::sin(t) * v));
  }
  return points;
}

Figure DemoFigure(double width_in, double height_in, double dpi) {
  Figure figure;
  figure.page = {width_in, height_in, dpi, kWhite};
  const double w = figure.page.WidthPt(), h = figure.page.HeightPt();
  figure.views.push_back({Camera{35.0, 22.0, Point::Zero(), 1.45}, Rect{0.0, 0.0, w, h}});
  const Rgba ink = Rgb8(0x22, 0x22, 0x22);
  const Rgba grid = Rgb8(0x99, 0x99, 0x99);

  Sphere sphere;
  sphere.fill = Rgb8(0xEE, 0xF1, 0xF5);
  sphere.outline = Stroke{ink, 0.8, {}, 0.0};
  figure.items.emplace_back(sphere);

  // Reference great circles, dashed where hidden.
  for (const Eigen::Vector3d& axis :
       {Eigen::Vector3d(Eigen::Vector3d::UnitZ()), Eigen::Vector3d(Eigen::Vector3d::UnitX())}) {
    Polyline circle;
    circle.points = CircleOnUnitSphere(axis, 0.5 * std::numbers::pi, 360);
    circle.view = 0;
    circle.closed = true;
    circle.stroke = {grid, 0.4, {}, 0.0};
    circle.behind = Stroke{WithAlpha(grid, 0.6), 0.4, {1.5, 1.5}, 0.0};
    figure.items.emplace_back(circle);
  }
  // "Orbits": circles around the x and z axes in the first three palette colours.
  const struct {
    Eigen::Vector3d axis;
    double angle;
    int color;
  } orbits[] = {{Eigen::Vector3d::UnitZ(), 0.35, 0},     {Eigen::Vector3d::UnitZ(), 0.7, 0},
                {-Eigen::Vector3d::UnitZ(), 0.5, 0},     {Eigen::Vector3d::UnitX(), 0.4, 2},
                {Eigen::Vector3d::UnitX(), 0.8, 2},      {-Eigen::Vector3d::UnitX(), 0.6, 2},
                {Eigen::Vector3d(0.0, 1.0, 1.0), 1.2, 4}};
  MarkerSet arrows;
  arrows.view = 0;
  arrows.style = {MarkerShape::kArrowHead, 4.5, ink, ink, 0.0};
  for (const auto& orbit : orbits) {
    Polyline line;
    line.points = CircleOnUnitSphere(orbit.axis, orbit.angle, 400);
    line.view = 0;
    line.closed = true;
    line.stroke = {kOkabeIto[static_cast<std::size_t>(orbit.color)], 1.1, {}, 0.0};
    line.behind = Stroke{WithAlpha(line.stroke.color, 0.35), 0.8, {}, 0.0};
    arrows.positions.push_back(line.points[0]);
    arrows.directions.push_back(line.points[1] - line.points[0]);
    figure.items.emplace_back(line);
  }
  arrows.style.fill = kOkabeIto[0];
  arrows.behind = MarkerStyle{MarkerShape::kArrowHead, 4.0, WithAlpha(ink, 0.3), ink, 0.0};
  figure.items.emplace_back(arrows);

  // Equilibria: maxima (filled circles), minima (hollow circles), saddles (crosses of squares).
  const auto equilibria = [&](std::vector<Point> at, MarkerShape shape, Rgba fill) {
    MarkerSet set;
    set.positions = std::move(at);
    set.view = 0;
    set.style = {shape, 5.0, fill, ink, 0.7};
    set.behind = MarkerStyle{shape, 4.0, WithAlpha(fill, 0.35), WithAlpha(ink, 0.35), 0.5};
    figure.items.emplace_back(set);
  };
  equilibria({Point::UnitZ(), -Point::UnitZ()}, MarkerShape::kCircle, ink);
  equilibria({Point::UnitX(), -Point::UnitX()}, MarkerShape::kCircle, kWhite);
  equilibria({Point::UnitY(), -Point::UnitY()}, MarkerShape::kSquare, kOkabeIto[5]);

  // Body axes and the unbalance direction, with labels at their tips.
  const struct {
    Eigen::Vector3d tip;
    const char* name;
  } axes[] = {{1.3 * Eigen::Vector3d::UnitX(), "x"},
              {1.3 * Eigen::Vector3d::UnitY(), "y"},
              {1.3 * Eigen::Vector3d::UnitZ(), "z"},
              {1.3 * Eigen::Vector3d(0.0, 0.6, 0.8), "d"}};
  for (const auto& axis : axes) {
    Polyline line;
    line.points = {axis.tip / 1.3, axis.tip};
    line.view = 0;
    line.stroke = {ink, 0.7, {}, 0.0};
    figure.items.emplace_back(line);
    MarkerSet head;
    head.positions = {axis.tip};
    head.directions = {axis.tip};
    head.view = 0;
    head.style = {MarkerShape::kArrowHead, 5.0, ink, ink, 0.0};
    figure.items.emplace_back(head);
    Text label;
    label.utf8 = axis.name;
    label.anchor = axis.tip * 1.08;
    label.view = 0;
    label.size_pt = 9.0;
    label.font = Font::kSerifItalic;
    label.halign = HAlign::kCenter;
    label.valign = VAlign::kMiddle;
    figure.items.emplace_back(label);
  }

  // Legend, top left, in page points.
  const double x0 = 8.0, y_top = h - 12.0, row = 11.0;
  const struct {
    const char* text;
    Rgba color;
  } entries[] = {{"2: about a maximum", kOkabeIto[0]},
                 {"2: about a minimum", kOkabeIto[2]},
                 {"3: seam orbit", kOkabeIto[4]}};
  for (std::size_t i = 0; i < std::size(entries); ++i) {
    const double y = y_top - static_cast<double>(i) * row;
    Polyline sample;
    sample.points = {Point(x0, y, 0.0), Point(x0 + 14.0, y, 0.0)};
    sample.stroke = {entries[i].color, 1.1, {}, 0.0};
    figure.items.emplace_back(sample);
    Text text;
    text.utf8 = entries[i].text;
    text.anchor = Point(x0 + 18.0, y, 0.0);
    text.size_pt = 7.0;
    text.valign = VAlign::kMiddle;
    text.color = ink;
    figure.items.emplace_back(text);
  }
  return figure;
}

}  // namespace gyrophase::figure
