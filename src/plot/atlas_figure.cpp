#include "plot/atlas_figure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "model/error.h"
#include "plot/atlas_legend.h"
#include "plot/category_fills.h"
#include "plot/plot_axes.h"

namespace gyrophase::plot {
namespace {

constexpr double kXRoom = 0.03;             // of the x range, either side of the data (curves)
constexpr double kYRoom = 0.08;             // of the y range, above and below the data (curves)
constexpr double kSingleValueRoom = 0.1;    // ± of a single value (±1 for 0)
constexpr double kSingleDecadeRoom = 0.5;   // ± decades of a single value on a log axis
constexpr double kPageMarginPt = 3.0;       // as plot_axes.cpp
constexpr double kLegendAbovePlotPt = 3.0;  // the legend's lowest row above the frame
// Above the legend: its 1.5 pt background and the page margin; without a legend, room for
// the top y tick label and a "×10ᵏ" factor above the frame.
constexpr double kAboveLegendPt = 1.5 + kPageMarginPt;
constexpr double kNoLegendTopPt = 12.0;
constexpr double kFactorGapPt = 4.0;  // between a "×10ᵏ" factor and the legend
constexpr double kCellOverlapPt = 0.5;
constexpr int kLayoutPasses = 4;  // area ↔ legend grid refinements

constexpr double kEmphasisedWidthPt = 1.0;
constexpr double kPlainWidthPt = 0.9;
constexpr double kDashOnPt = 3.0, kDashOffPt = 1.8;
constexpr double kSeriesMarkerPt = 4.4;
constexpr double kHollowEdgePt = 0.8;
constexpr double kMarkPt = 6.0;
constexpr double kMarkEdgePt = 0.9;
constexpr double kBoundaryPt = 2.6;
constexpr double kBoundaryRimPt = 0.5;

constexpr std::array<figure::MarkerShape, 4> kSeriesShapes{
    figure::MarkerShape::kCircle, figure::MarkerShape::kSquare, figure::MarkerShape::kTriangleUp,
    figure::MarkerShape::kTriangleDown};
// Okabe–Ito indices (figure/color.h): blue, vermillion, bluish green, orange, reddish purple,
// sky blue.
constexpr std::array<int, 6> kSeriesColors{4, 5, 2, 0, 6, 1};

std::string Where(const char* figure, const std::string& what) {
  return std::string(figure) + ": " + what;
}

std::string Inches(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

// Throws InputError naming the point (`what()`, built only then) when it cannot be drawn.
template <class What>
void RequireDrawable(const Eigen::Vector2d& p, bool x_log, bool y_log, const char* figure,
                     const What& what) {
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
    throw InputError(Where(figure, what() + " has a non-finite coordinate"));
  if (x_log && !(p.x() > 0.0))
    throw InputError(Where(figure, what() + " has x <= 0 on a log x axis"));
  if (y_log && !(p.y() > 0.0))
    throw InputError(Where(figure, what() + " has y <= 0 on a log y axis"));
}

// [lo, hi] with `room` of its span either side (in log10 on a log axis); a single value gets
// ±kSingleValueRoom of itself (±1 for 0) or ±kSingleDecadeRoom decades.
Axis PaddedAxis(double lo, double hi, double room, bool log, std::string label) {
  Axis axis;
  axis.scale = log ? AxisScale::kLog : AxisScale::kLinear;
  axis.label = std::move(label);
  if (log) {
    double a = std::log10(lo), b = std::log10(hi);
    const double pad = b > a ? room * (b - a) : kSingleDecadeRoom;
    a -= pad;
    b += pad;
    axis.min = std::pow(10.0, a);
    axis.max = std::pow(10.0, b);
  } else {
    const double pad =
        hi > lo ? room * (hi - lo) : (lo != 0.0 ? kSingleValueRoom * std::abs(lo) : 1.0);
    axis.min = lo - pad;
    axis.max = hi + pad;
  }
  return axis;
}

struct AtlasLayout {
  figure::Rect area;
  AtlasLegendLayout legend;
  double legend_left = kPageMarginPt;
};

// The plot area and the legend rows above it (atlas_legend.h), refined until the rows fit the
// width from the page margin (or from a "×10ᵏ" factor above the y axis) to the plot's right
// edge.
AtlasLayout LayOut(const figure::Page& page, const Axis& x, const Axis& y,
                   const std::vector<AtlasLegendEntry>& entries, const figure::FigureStyle& style,
                   const figure::FontSet& fonts, const char* name) {
  AtlasLayout layout;
  double right = page.WidthPt() - kPageMarginPt;
  const auto same_grid = [](const AtlasLegendLayout& a, const AtlasLegendLayout& b) {
    return a.rows.size() == b.rows.size() && a.column_widths.size() == b.column_widths.size();
  };
  for (int pass = 0; pass < kLayoutPasses; ++pass) {
    layout.legend = WrapAtlasLegend(entries, right - layout.legend_left, style, fonts);
    const double top_pt = layout.legend.rows.empty()
                              ? kNoLegendTopPt
                              : layout.legend.height + kLegendAbovePlotPt + kAboveLegendPt;
    layout.area = PlotAreaFor(page, x, y, style, fonts, top_pt);
    if (!(layout.area.width >= kAtlasMinPlotPt && layout.area.height >= kAtlasMinPlotPt))
      throw InputError(Where(name, "the page (" + Inches(page.width_in) + " × " +
                                       Inches(page.height_in) +
                                       " in) leaves no room for the plot and its legend"));
    right = layout.area.x + layout.area.width;
    // A "×10ᵏ" factor of the y axis sits above the frame's left end, beside the legend's
    // lowest row: the legend starts right of it.
    figure::Figure scratch;
    PlotAxes(layout.area, x, y, style, fonts).Draw(scratch, style, fonts);
    double left = kPageMarginPt;
    for (const figure::Item& item : scratch.items) {
      const auto* text = std::get_if<figure::Text>(&item);
      if (text && text->anchor.y() > layout.area.y + layout.area.height &&
          text->utf8.rfind("×10", 0) == 0)
        left = std::max(left, text->anchor.x() +
                                  TextWidthPt(fonts, text->font, text->utf8, text->size_pt) +
                                  kFactorGapPt);
    }
    layout.legend_left = left;
    // Done when the grid for the area's width has the rows and columns the area was made for
    // (then its height, and so the area, stay the same).
    const AtlasLegendLayout refit = WrapAtlasLegend(entries, right - left, style, fonts);
    if (same_grid(refit, layout.legend)) {
      layout.legend = refit;
      break;
    }
  }
  return layout;
}

void DrawLegendOf(figure::Figure& figure, const AtlasLayout& layout,
                  const figure::FigureStyle& style, const figure::FontSet& fonts) {
  if (layout.legend.rows.empty()) return;
  const double top = layout.area.y + layout.area.height + kLegendAbovePlotPt + layout.legend.height;
  DrawAtlasLegend(figure, layout.legend, layout.legend_left, layout.area.x + layout.area.width, top,
                  style, fonts);
  if (layout.legend.too_wide)
    figure.notes.push_back("a legend entry is wider than the page: it reaches past the margin");
}

// Whether a branch shows its points as markers (a lone point always does).
bool Marked(const std::vector<Eigen::Vector2d>& branch) {
  return branch.size() <= static_cast<std::size_t>(kMaxMarkedPoints);
}

struct SeriesLook {
  figure::Stroke stroke;
  figure::MarkerStyle marker;
  bool markers = false;  // some branch shows its points (the legend's sample has the marker)
};

SeriesLook LookOf(const AtlasCurveData::Series& series, std::size_t index,
                  const figure::FigureStyle& style) {
  const figure::Rgba color = style.name == figure::StyleName::kPaper
                                 ? style.ink
                                 : figure::kOkabeIto[static_cast<std::size_t>(
                                       kSeriesColors[index % kSeriesColors.size()])];
  SeriesLook look;
  look.stroke = series.emphasised
                    ? figure::Stroke{color, kEmphasisedWidthPt, {}, 0.0}
                    : figure::Stroke{color, kPlainWidthPt, {kDashOnPt, kDashOffPt}, 0.0};
  const figure::MarkerShape shape = kSeriesShapes[index % kSeriesShapes.size()];
  look.marker = series.emphasised ? figure::MarkerStyle{shape, kSeriesMarkerPt, color, color, 0.0}
                                  : figure::MarkerStyle{shape, kSeriesMarkerPt, style.background,
                                                        color, kHollowEdgePt};
  look.markers = std::any_of(series.branches.begin(), series.branches.end(),
                             [](const auto& branch) { return Marked(branch); });
  return look;
}

figure::MarkerStyle MarkStyle(const figure::FigureStyle& style) {
  return {figure::MarkerShape::kDiamond, kMarkPt, style.background, style.ink, kMarkEdgePt};
}

figure::MarkerStyle BoundaryStyle(const figure::FigureStyle& style) {
  return {figure::MarkerShape::kCircle, kBoundaryPt, style.ink, style.background, kBoundaryRimPt};
}

// `name`: "x grid", "y grid" or "grid".
void RequireGrid(const std::vector<double>& values, bool log, const std::string& name) {
  constexpr const char* kName = "atlas map";
  if (values.size() < 2)
    throw InputError(Where(kName, name + " has " + std::to_string(values.size()) +
                                      " values; a map needs at least two per axis"));
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string value = name + " value " + std::to_string(i);
    if (!std::isfinite(values[i])) throw InputError(Where(kName, value + " is not finite"));
    if (log && !(values[i] > 0.0)) throw InputError(Where(kName, value + " is <= 0 on a log axis"));
    if (i > 0 && !(values[i] > values[i - 1]))
      throw InputError(
          Where(kName, name + " is not strictly ascending at value " + std::to_string(i)));
  }
}

}  // namespace

std::vector<double> CellEdges(const std::vector<double>& values, bool log) {
  RequireGrid(values, log, "grid");
  std::vector<double> t;
  for (double v : values) t.push_back(log ? std::log10(v) : v);
  std::vector<double> edges;
  edges.push_back(t[0] - 0.5 * (t[1] - t[0]));
  for (std::size_t i = 0; i + 1 < t.size(); ++i) edges.push_back(0.5 * (t[i] + t[i + 1]));
  const std::size_t n = t.size();
  edges.push_back(t[n - 1] + 0.5 * (t[n - 1] - t[n - 2]));
  if (log)
    for (double& e : edges) e = std::pow(10.0, e);
  return edges;
}

figure::Figure AtlasCurveFigure(const AtlasCurveData& data, const AtlasFigureOptions& options) {
  constexpr const char* kName = "atlas curve figure";
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  const auto cover = [&](const Eigen::Vector2d& p, const auto& what) {
    RequireDrawable(p, data.x_log, data.y_log, kName, what);
    x_lo = std::min(x_lo, p.x());
    x_hi = std::max(x_hi, p.x());
    y_lo = std::min(y_lo, p.y());
    y_hi = std::max(y_hi, p.y());
  };
  for (std::size_t s = 0; s < data.series.size(); ++s)
    for (std::size_t b = 0; b < data.series[s].branches.size(); ++b)
      for (std::size_t i = 0; i < data.series[s].branches[b].size(); ++i)
        cover(data.series[s].branches[b][i], [&] {
          return "series " + std::to_string(s) + " (\"" + data.series[s].label + "\") branch " +
                 std::to_string(b) + " point " + std::to_string(i);
        });
  for (std::size_t i = 0; i < data.marks.size(); ++i)
    cover(data.marks[i], [&] { return "mark " + std::to_string(i); });
  if (!(x_hi >= x_lo))
    throw InputError(Where(kName, "no data: no series branch or mark has a point"));

  const figure::FigureStyle& style = options.style;
  const figure::FontSet fonts(options.font_directory);
  figure::Figure figure;
  figure.page = {options.width_in, options.height_in, options.dpi, style.background};
  const Axis x = PaddedAxis(x_lo, x_hi, kXRoom, data.x_log, data.x_label);
  const Axis y = PaddedAxis(y_lo, y_hi, kYRoom, data.y_log, data.y_label);

  std::vector<SeriesLook> looks;
  std::vector<AtlasLegendEntry> entries;
  for (std::size_t s = 0; s < data.series.size(); ++s) {
    looks.push_back(LookOf(data.series[s], s, style));
    if (!data.series[s].label.empty())
      entries.push_back({data.series[s].label, looks.back().stroke,
                         looks.back().markers ? std::optional(looks.back().marker) : std::nullopt,
                         std::nullopt});
  }
  if (!data.marks.empty() && !data.mark_label.empty())
    entries.push_back({data.mark_label, std::nullopt, MarkStyle(style), std::nullopt});
  const AtlasLayout layout = LayOut(figure.page, x, y, entries, style, fonts, kName);
  const PlotAxes axes(layout.area, x, y, style, fonts);

  for (std::size_t s = 0; s < data.series.size(); ++s) {
    for (const std::vector<Eigen::Vector2d>& branch : data.series[s].branches) {
      if (branch.size() < 2) continue;  // a lone point is its marker
      figure::Polyline line;
      for (const Eigen::Vector2d& p : branch) line.points.push_back(axes.ToPage(p.x(), p.y()));
      line.stroke = looks[s].stroke;
      line.clip = layout.area;
      line.id = "series " + std::to_string(s);
      figure.items.emplace_back(std::move(line));
    }
  }
  axes.Draw(figure, style, fonts);
  for (std::size_t s = 0; s < data.series.size(); ++s) {
    figure::MarkerSet markers;
    markers.style = looks[s].marker;
    markers.id = "series " + std::to_string(s) + " points";
    for (const std::vector<Eigen::Vector2d>& branch : data.series[s].branches)
      if (Marked(branch))
        for (const Eigen::Vector2d& p : branch)
          markers.positions.push_back(axes.ToPage(p.x(), p.y()));
    if (!markers.positions.empty()) figure.items.emplace_back(std::move(markers));
  }
  if (!data.marks.empty()) {
    figure::MarkerSet marks;
    marks.style = MarkStyle(style);
    marks.id = "marks";
    for (const Eigen::Vector2d& p : data.marks)
      marks.positions.push_back(axes.ToPage(p.x(), p.y()));
    figure.items.emplace_back(std::move(marks));
  }
  DrawLegendOf(figure, layout, style, fonts);
  return figure;
}

figure::Figure AtlasMapFigure(const AtlasMapData& data, const AtlasFigureOptions& options) {
  constexpr const char* kName = "atlas map";
  RequireGrid(data.x, data.x_log, "x grid");
  RequireGrid(data.y, data.y_log, "y grid");
  const std::size_t nx = data.x.size(), ny = data.y.size();
  if (data.category.size() != nx * ny)
    throw InputError(Where(kName, "category has " + std::to_string(data.category.size()) +
                                      " cells, the grid " + std::to_string(nx) + " × " +
                                      std::to_string(ny) + " = " + std::to_string(nx * ny)));
  if (data.categories.empty()) throw InputError(Where(kName, "no categories to name"));
  bool no_data = false;
  for (std::size_t i = 0; i < data.category.size(); ++i) {
    const int k = data.category[i];
    if (k < -1 || k >= static_cast<int>(data.categories.size()))
      throw InputError(Where(kName, "cell " + std::to_string(i) + " has category " +
                                        std::to_string(k) + ", not in [-1, " +
                                        std::to_string(data.categories.size()) + ")"));
    no_data = no_data || k == -1;
  }
  for (std::size_t i = 0; i < data.boundary.size(); ++i)
    RequireDrawable(data.boundary[i], data.x_log, data.y_log, kName,
                    [&] { return "boundary point " + std::to_string(i); });
  for (std::size_t i = 0; i < data.boundary_lines.size(); ++i)
    for (std::size_t j = 0; j < data.boundary_lines[i].size(); ++j)
      RequireDrawable(data.boundary_lines[i][j], data.x_log, data.y_log, kName, [&] {
        return "boundary line " + std::to_string(i) + " point " + std::to_string(j);
      });

  const figure::FigureStyle& style = options.style;
  const figure::FontSet fonts(options.font_directory);
  figure::Figure figure;
  figure.page = {options.width_in, options.height_in, options.dpi, style.background};
  const std::vector<double> ex = CellEdges(data.x, data.x_log), ey = CellEdges(data.y, data.y_log);
  const Axis x{ex.front(), ex.back(), data.x_log ? AxisScale::kLog : AxisScale::kLinear,
               data.x_label};
  const Axis y{ey.front(), ey.back(), data.y_log ? AxisScale::kLog : AxisScale::kLinear,
               data.y_label};

  std::vector<AtlasLegendEntry> entries;
  for (std::size_t k = 0; k < data.categories.size(); ++k)
    entries.push_back({data.categories[k], std::nullopt, std::nullopt,
                       CategoryFillFor(static_cast<int>(k), style)});
  if (no_data) entries.push_back({"no data", std::nullopt, std::nullopt, NoDataFill(style)});
  if (!data.boundary.empty())
    entries.push_back({"boundary", std::nullopt, BoundaryStyle(style), std::nullopt});
  const int distinct = DistinctCategoryFills(style);
  if (static_cast<int>(data.categories.size()) > distinct)
    figure.notes.push_back(std::to_string(data.categories.size()) + " categories but the " +
                           ToString(style.name) + " style has " + std::to_string(distinct) +
                           " distinct fills: categories k and k + " + std::to_string(distinct) +
                           " look the same");
  const AtlasLayout layout = LayOut(figure.page, x, y, entries, style, fonts, kName);
  const PlotAxes axes(layout.area, x, y, style, fonts);

  // The cells, row by row from the bottom, runs of one category as one rectangle.
  for (std::size_t iy = 0; iy < ny; ++iy) {
    for (std::size_t ix = 0; ix < nx;) {
      const int k = data.category[ix * ny + iy];
      std::size_t end = ix + 1;
      while (end < nx && data.category[end * ny + iy] == k) ++end;
      const double x0 = axes.PageX(ex[ix]), x1 = axes.PageX(ex[end]);
      const double y0 = axes.PageY(ey[iy]), y1 = axes.PageY(ey[iy + 1]);
      AddCategoryFill(figure, {x0, y0, x1 - x0, y1 - y0},
                      k < 0 ? NoDataFill(style) : CategoryFillFor(k, style), "cell hatch",
                      kCellOverlapPt, layout.area);
      ix = end;
    }
  }
  axes.Draw(figure, style, fonts);
  for (const std::vector<Eigen::Vector2d>& l : data.boundary_lines) {
    if (l.size() < 2) continue;
    figure::Polyline line;
    for (const Eigen::Vector2d& p : l) line.points.push_back(axes.ToPage(p.x(), p.y()));
    line.stroke = figure::Stroke{style.ink, kEmphasisedWidthPt, {}, 0.0};
    line.clip = layout.area;
    line.id = "boundary line";
    figure.items.emplace_back(std::move(line));
  }
  if (!data.boundary.empty()) {
    figure::MarkerSet boundary;
    boundary.style = BoundaryStyle(style);
    boundary.clip = layout.area;
    boundary.id = "boundary";
    for (const Eigen::Vector2d& p : data.boundary)
      boundary.positions.push_back(axes.ToPage(p.x(), p.y()));
    figure.items.emplace_back(std::move(boundary));
  }
  DrawLegendOf(figure, layout, style, fonts);
  return figure;
}

}  // namespace gyrophase::plot
