#pragma once
// The atlas of a parameter study (`gyrophase sweep --plot`): figures of a result over the
// varied keys, built from plain data (the caller converts its table), so that this room knows
// nothing of sweeps.
//
// Curve figure (one varied key): each series is a set of branches, polylines in data units,
// e.g. the stable and the unstable stationary speeds against a parameter. An emphasised
// series is drawn solid with filled markers, the others dashed with hollow markers; markers sit
// on the data points of each branch of at most kMaxMarkedPoints points (denser branches are
// lines only; a branch of one point is its marker). In the paper style every series is ink, told apart by emphasis and marker shape
// (circle, square, triangle up, triangle down, cycling); in the color style each series also
// takes an Okabe–Ito colour (blue, vermillion, bluish green, orange, reddish purple, sky blue,
// cycling). `marks` (fold points, located boundaries) are hollow ink diamonds. Ranges: x covers
// the data with 3 % room either side, y with 8 % (in log10 on a log axis); a series or a range
// that is a single value gets ±10 % of it (±1 for 0; half a decade on a log axis).
//
// Map figure (two varied keys): each grid point (x[ix], y[iy]) is the centre of a cell whose
// edges lie halfway between neighbouring grid values (geometrically halfway, in log10, on a
// log axis), the outer cells as wide as their inner neighbour's half step on both sides; the
// axes span the outer edges. A cell is filled with its category's fill (category_fills.h:
// greys and hatching in the paper style, Okabe–Ito colours in the color style), a cell without
// data (-1) with the no-data fill (background, grey cross hatch). Neighbouring cells of one
// category are drawn as one rectangle per grid row. `boundary` points (located by refinement)
// are small ink discs with a background rim, over the cells.
//
// Both: axes, ticks and labels as the spin-up figure (plot_axes.h). The legend sits above the
// plot in a grid right-aligned with it (atlas_legend.h: the spin-up figure's one-row legend
// while it fits, else aligned columns, as many as fit from the page margin, or from a "×10ᵏ"
// factor above the y axis, to the plot's right edge): series (line and marker sample), then
// the marks (mark_label); or each category with a swatch of its fill, then "no data" where a
// cell has none, then "boundary" where there are boundary points. Series or marks with an
// empty label have no entry. Figure::notes say when categories share fills (more categories
// than the style has fills) and when a legend entry is wider than the page.
//
// Failure: InputError (model/error.h) for data that cannot be drawn: no point at all, a
// non-finite coordinate, x <= 0 (y <= 0) on a log axis; for a map also a grid of fewer than
// two values per axis or not strictly ascending, a category list of the wrong size (not
// x.size() × y.size()) or an index outside [-1, categories.size()), no categories; and when the
// page leaves the plot less than kAtlasMinPlotPt each way. From FontSet when the DejaVu fonts
// are missing.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "figure/text_layout.h"

namespace gyrophase::plot {

inline constexpr double kAtlasHeightIn = 2.8;    // default page: 3.5 in × 2.8 in
inline constexpr int kMaxMarkedPoints = 40;      // a branch with more points has no markers
inline constexpr double kAtlasMinPlotPt = 30.0;  // the plot area at least this wide and tall

// The page (as SpinUpFigureOptions, spinup_figure.h).
struct AtlasFigureOptions {
  figure::FigureStyle style = figure::MakeStyle(figure::StyleName::kPaper);
  double width_in = figure::kSingleColumnIn;
  double height_in = kAtlasHeightIn;
  double dpi = figure::kDefaultDpi;
  std::filesystem::path font_directory = figure::kDejaVuDirectory;
};

// One varied key: curves of a result against it.
struct AtlasCurveData {
  std::string x_label;  // with units, e.g. "ρ (m)"
  std::string y_label;
  bool x_log = false;
  bool y_log = false;
  struct Series {
    std::string label;       // legend text; empty: no entry
    bool emphasised = true;  // solid, filled markers (e.g. stable); else dashed, hollow
    std::vector<std::vector<Eigen::Vector2d>> branches;  // polylines in data units (x, y)
  };
  std::vector<Series> series;
  std::vector<Eigen::Vector2d> marks;  // e.g. fold points: markers named mark_label
  std::string mark_label;              // e.g. "fold"; empty: no entry
};

figure::Figure AtlasCurveFigure(const AtlasCurveData& data, const AtlasFigureOptions& options = {});

// Two varied keys: a map of the plane coloured by a category per grid cell.
struct AtlasMapData {
  std::string x_label;
  std::string y_label;
  bool x_log = false;
  bool y_log = false;
  std::vector<double> x;  // the grid values, strictly ascending, at least two
  std::vector<double> y;
  // Size x.size() × y.size(), index ix·y.size() + iy: an index into `categories`, or -1 for
  // no data.
  std::vector<int> category;
  std::vector<std::string> categories;    // legend texts, e.g. "4c2s-hom", "2 stable speeds"
  std::vector<Eigen::Vector2d> boundary;  // located boundary points (data units)
  // The boundary points joined where they trace a line (data units): drawn as solid ink lines
  // under the points.
  std::vector<std::vector<Eigen::Vector2d>> boundary_lines;
};

figure::Figure AtlasMapFigure(const AtlasMapData& data, const AtlasFigureOptions& options = {});

// The cell edges of a grid axis (see above): size values.size() + 1, ascending. Requires at
// least two strictly ascending values (positive when `log`).
std::vector<double> CellEdges(const std::vector<double>& values, bool log);

}  // namespace gyrophase::plot
