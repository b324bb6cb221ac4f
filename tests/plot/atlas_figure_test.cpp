// The atlas figures (plot/atlas_figure.h) from data built here: a saddle-node fold of a stable
// and an unstable branch beside a second stable branch (curves), and three categories on a
// 12 × 9 grid with a log x axis, a corner without data and the boundary points between the
// categories (map). Checked with the layout audit (figure/layout_audit.h) on several pages and
// both styles, for determinism, on rendered pixels at the cell centres (the fills written out
// from category_fills.h's table, the cell centres from the grid), and for the errors of bad
// data.
//
// GYROPHASE_ATLAS_PNG_DIR=DIR writes the figures as PNG files into DIR, to look at.

#include "plot/atlas_figure.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "figure/layout_audit.h"
#include "figure_render_test_util.h"
#include "io/png.h"
#include "model/error.h"

namespace gyrophase::plot {
namespace {

using testing::RendererFor;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kFoldX = 0.04, kFoldY = 100.0;

// y = kFoldY ± scale·√(kFoldX − x) on x ∈ [0, kFoldX] (stable +, unstable −), meeting at the
// fold; a second stable branch y = 20 + 2000 x over the same range. `y_scale` multiplies every y;
// `x_log` moves every x by +0.001 and draws x on a log axis.
AtlasCurveData FoldCurves(double y_scale = 1.0, bool x_log = false) {
  AtlasCurveData data;
  data.x_label = "ρ (m)";
  data.y_label = "Ω (rad/s)";
  AtlasCurveData::Series stable{"stable speed", true, {{}, {}}};
  AtlasCurveData::Series unstable{"unstable speed", false, {{}}};
  constexpr int kPoints = 21;
  for (int i = 0; i < kPoints; ++i) {
    const double x = kFoldX * i / (kPoints - 1.0), shown = x_log ? x + 0.001 : x;
    const double r = 1000.0 * std::sqrt(kFoldX - x);
    stable.branches[0].emplace_back(shown, y_scale * (kFoldY + r));
    unstable.branches[0].emplace_back(shown, y_scale * (kFoldY - r));
    stable.branches[1].emplace_back(shown, y_scale * (20.0 + 2000.0 * x));
  }
  data.series = {stable, unstable};
  data.x_log = x_log;
  data.marks = {{x_log ? kFoldX + 0.001 : kFoldX, y_scale * kFoldY}};
  data.mark_label = "fold";
  return data;
}

constexpr int kNx = 12, kNy = 9;

int CategoryAt(int ix, int iy) {
  if (ix >= 10 && iy >= 7) return -1;  // no data in the upper right corner
  const double f = iy - 0.6 * ix;
  return f < 0.0 ? 0 : (f < 3.0 ? 1 : 2);
}

// x: 12 values 10^(-2 + 3k/11) (log axis), y: 0, 50, …, 400; boundary points on the cell edges
// (halfway between grid values) where the category changes between vertical neighbours.
AtlasMapData ThreeCategoryMap() {
  AtlasMapData data;
  data.x_label = "e (m)";
  data.y_label = "Ω₀ (rad/s)";
  data.x_log = true;
  for (int i = 0; i < kNx; ++i) data.x.push_back(std::pow(10.0, -2.0 + 3.0 * i / (kNx - 1.0)));
  for (int i = 0; i < kNy; ++i) data.y.push_back(50.0 * i);
  for (int ix = 0; ix < kNx; ++ix)
    for (int iy = 0; iy < kNy; ++iy) data.category.push_back(CategoryAt(ix, iy));
  data.categories = {"4c2s-hom", "2c1s", "2 stable speeds"};
  for (int ix = 0; ix < kNx; ++ix)
    for (int iy = 0; iy + 1 < kNy; ++iy) {
      const int a = CategoryAt(ix, iy), b = CategoryAt(ix, iy + 1);
      if (a >= 0 && b >= 0 && a != b) data.boundary.emplace_back(data.x[ix], 50.0 * iy + 25.0);
    }
  return data;
}

struct PageSize {
  const char* name;
  double width_in, height_in;
};
constexpr PageSize kPages[] = {{"3.5x2.8in", 3.5, 2.8}, {"2.5x2in", 2.5, 2.0}, {"7x5in", 7.0, 5.0}};

AtlasFigureOptions OptionsFor(const PageSize& page, figure::StyleName style, double dpi) {
  AtlasFigureOptions o;
  o.style = figure::MakeStyle(style);
  o.width_in = page.width_in;
  o.height_in = page.height_in;
  o.dpi = dpi;
  return o;
}

// The plot's frame: the closed polyline without an id (plot_axes.h PlotAxes::Draw).
figure::Rect PlotFrame(const figure::Figure& f) {
  for (const figure::Item& item : f.items)
    if (const auto* line = std::get_if<figure::Polyline>(&item))
      if (line->closed && line->id.empty() && line->points.size() == 4) {
        const figure::Point& a = line->points[0];
        const figure::Point& c = line->points[2];
        return {a.x(), a.y(), c.x() - a.x(), c.y() - a.y()};
      }
  ADD_FAILURE() << "no plot frame";
  return {};
}

std::vector<std::string> Texts(const figure::Figure& f) {
  std::vector<std::string> texts;
  for (const figure::Item& item : f.items)
    if (const auto* text = std::get_if<figure::Text>(&item)) texts.push_back(text->utf8);
  return texts;
}

bool Has(const std::vector<std::string>& texts, const std::string& t) {
  return std::find(texts.begin(), texts.end(), t) != texts.end();
}

// Audit clean: nothing off the page, no text over text or crossed by a curve, the legend's
// texts above the plot's frame.
void ExpectCleanLayout(const figure::Figure& f, const std::string& where,
                       bool notes_expected = false) {
  const figure::FontSet fonts;
  const figure::LayoutAudit audit = figure::AuditLayout(f, fonts);
  EXPECT_EQ(audit.outside_page, 0) << where;
  EXPECT_EQ(audit.text_overlaps, 0) << where;
  EXPECT_EQ(audit.label_curve_overlaps, 0) << where;
  const figure::Rect frame = PlotFrame(f);
  for (const figure::AuditEntry& e : audit.entries)
    if (e.names == "legend") {
      EXPECT_GE(e.box.y, frame.y + frame.height) << where << " " << e.label;
    }
  if (!notes_expected) {
    EXPECT_TRUE(f.notes.empty()) << where << ": " << (f.notes.empty() ? "" : f.notes.front());
  }
}

void MaybeWritePng(const figure::Figure& f, const std::string& name) {
  const char* dir = std::getenv("GYROPHASE_ATLAS_PNG_DIR");
  if (!dir) return;
  const figure::Image image = RendererFor(render::Backend::kOsmesa).Render(f);
  io::WritePng((std::filesystem::path(dir) / name).string(), image, {{"Software", "gyrophase"}});
}

TEST(AtlasFigure, CurveLayoutIsCleanOnEveryPageAndStyle) {
  struct Variant {
    const char* name;
    double y_scale;
    bool x_log;
  };
  // ×1e5: a "×10ᵏ" factor above the y axis, beside the legend.
  constexpr Variant kVariants[] = {{"", 1.0, false}, {"_scaled", 1e5, false}, {"_log", 1.0, true}};
  for (const Variant& v : kVariants) {
    for (const PageSize& page : kPages) {
      for (const figure::StyleName style : {figure::StyleName::kPaper, figure::StyleName::kColor}) {
        const figure::Figure f =
            AtlasCurveFigure(FoldCurves(v.y_scale, v.x_log), OptionsFor(page, style, 100));
        const std::string name =
            "curve_" + std::string(page.name) + "_" + figure::ToString(style) + v.name;
        ExpectCleanLayout(f, name);
        MaybeWritePng(f, name + ".png");
        const std::vector<std::string> texts = Texts(f);
        for (const char* t : {"stable speed", "unstable speed", "fold", "ρ (m)", "Ω (rad/s)"})
          EXPECT_TRUE(Has(texts, t)) << name << " " << t;
      }
    }
  }
  MaybeWritePng(AtlasCurveFigure(FoldCurves()), "atlas_curve.png");
  MaybeWritePng(AtlasCurveFigure(FoldCurves(1e5), OptionsFor(kPages[0], figure::StyleName::kColor,
                                                             figure::kDefaultDpi)),
                "atlas_curve_color.png");
}

TEST(AtlasFigure, MapLayoutIsCleanOnEveryPageAndStyle) {
  for (const PageSize& page : kPages) {
    for (const figure::StyleName style : {figure::StyleName::kPaper, figure::StyleName::kColor}) {
      const figure::Figure f = AtlasMapFigure(ThreeCategoryMap(), OptionsFor(page, style, 100));
      const std::string where = std::string(page.name) + " " + figure::ToString(style);
      ExpectCleanLayout(f, where);
      MaybeWritePng(f, "map_" + std::string(page.name) + "_" + figure::ToString(style) + ".png");
      const std::vector<std::string> texts = Texts(f);
      for (const char* t :
           {"4c2s-hom", "2c1s", "2 stable speeds", "no data", "boundary", "e (m)", "Ω₀ (rad/s)"})
        EXPECT_TRUE(Has(texts, t)) << where << " " << t;
      // Independently of the audit: nothing drawn reaches the page's edge.
      const figure::Image image = RendererFor(render::Backend::kOsmesa).Render(f);
      EXPECT_EQ(testing::InkedBorderPixels(image, figure::kWhite), 0) << where;
    }
  }
  // Long category names and a log y axis: the legend in one column where two do not fit.
  AtlasMapData data = ThreeCategoryMap();
  data.categories = {"4 centres, 2 saddles, homoclinic", "2 centres, 1 saddle",
                     "2 stable speeds, 1 unstable"};
  data.y_log = true;
  for (double& v : data.y) v += 10.0;
  for (Eigen::Vector2d& p : data.boundary) p.y() = std::sqrt((p.y() - 15.0) * (p.y() + 35.0));
  for (const PageSize& page : kPages) {
    const figure::Figure f = AtlasMapFigure(data, OptionsFor(page, figure::StyleName::kPaper, 100));
    ExpectCleanLayout(f, std::string("long names ") + page.name);
    MaybeWritePng(f, "map_long_" + std::string(page.name) + ".png");
    EXPECT_TRUE(Has(Texts(f), data.categories[0])) << page.name;
  }
  MaybeWritePng(AtlasMapFigure(ThreeCategoryMap()), "atlas_map.png");
  MaybeWritePng(AtlasMapFigure(ThreeCategoryMap(), OptionsFor(kPages[0], figure::StyleName::kColor,
                                                              figure::kDefaultDpi)),
                "atlas_map_color.png");
}

TEST(AtlasFigure, TheSameDataGiveTheSameFigure) {
  const figure::FontSet fonts;
  const auto same = [&](const figure::Figure& a, const figure::Figure& b) {
    ASSERT_EQ(a.items.size(), b.items.size());
    const figure::LayoutAudit audit_a = figure::AuditLayout(a, fonts);
    const figure::LayoutAudit audit_b = figure::AuditLayout(b, fonts);
    ASSERT_EQ(audit_a.entries.size(), audit_b.entries.size());
    for (std::size_t i = 0; i < audit_a.entries.size(); ++i) {
      const figure::AuditEntry &p = audit_a.entries[i], &q = audit_b.entries[i];
      EXPECT_EQ(p.item, q.item);
      EXPECT_EQ(p.label, q.label);
      EXPECT_EQ(p.box.x, q.box.x);
      EXPECT_EQ(p.box.y, q.box.y);
      EXPECT_EQ(p.box.width, q.box.width);
      EXPECT_EQ(p.box.height, q.box.height);
    }
    render::Renderer& renderer = RendererFor(render::Backend::kOsmesa);
    EXPECT_TRUE(renderer.Render(a) == renderer.Render(b));
  };
  const AtlasFigureOptions o = OptionsFor(kPages[0], figure::StyleName::kColor, 100);
  same(AtlasCurveFigure(FoldCurves(), o), AtlasCurveFigure(FoldCurves(), o));
  same(AtlasMapFigure(ThreeCategoryMap(), o), AtlasMapFigure(ThreeCategoryMap(), o));
}

// The pixel at each cell's centre has its category's fill: the cell centre from the grid (x in
// log10, the axes spanning the outer cell edges, halfway beyond the outer values), the fills
// from category_fills.h's table (paper: greys E6, 9C, 4A for categories 0, 1, 2; color:
// Okabe–Ito sky blue, vermillion, bluish green).
TEST(AtlasFigure, EachCellCentreShowsItsCategoryFill) {
  const AtlasMapData data = ThreeCategoryMap();
  const std::array<figure::Rgba, 3> paper{figure::Rgb8(0xE6, 0xE6, 0xE6),
                                          figure::Rgb8(0x9C, 0x9C, 0x9C),
                                          figure::Rgb8(0x4A, 0x4A, 0x4A)};
  const std::array<figure::Rgba, 3> color{figure::Rgb8(0x56, 0xB4, 0xE9),
                                          figure::Rgb8(0xD5, 0x5E, 0x00),
                                          figure::Rgb8(0x00, 0x9E, 0x73)};
  const double lx0 = -2.0 - 1.5 / (kNx - 1.0), lx1 = 1.0 + 1.5 / (kNx - 1.0);  // log10 edges
  const double y0 = -25.0, y1 = 425.0;
  for (const figure::StyleName style : {figure::StyleName::kPaper, figure::StyleName::kColor}) {
    const AtlasFigureOptions o = OptionsFor(kPages[0], style, 150);
    const figure::Figure f = AtlasMapFigure(data, o);
    const figure::Rect frame = PlotFrame(f);
    const figure::Image image = RendererFor(render::Backend::kOsmesa).Render(f);
    int checked = 0;
    for (int ix = 0; ix < kNx; ++ix) {
      for (int iy = 0; iy < kNy; ++iy) {
        const int k = CategoryAt(ix, iy);
        if (k < 0) continue;  // the no-data hatch may cross the centre
        const double px = frame.x + frame.width * (std::log10(data.x[ix]) - lx0) / (lx1 - lx0);
        const double py = frame.y + frame.height * (data.y[iy] - y0) / (y1 - y0);
        const testing::PixelPoint at = testing::ToPixel(px, py, o.dpi, image.height);
        const std::uint8_t* pixel = image.Pixel(int(std::lround(at.x)), int(std::lround(at.y)));
        const figure::Rgba expected = (style == figure::StyleName::kPaper ? paper : color)[k];
        EXPECT_TRUE(testing::Near(pixel, expected, 2))
            << figure::ToString(style) << " cell " << ix << "," << iy << ": " << int(pixel[0])
            << " " << int(pixel[1]) << " " << int(pixel[2]);
        ++checked;
      }
    }
    EXPECT_EQ(checked, kNx * kNy - 4);
    // Across each edge between horizontal neighbours of different categories (halfway between
    // their x in log10), 2 px either side: the left and the right cell's fill.
    int edges = 0;
    for (int ix = 0; ix + 1 < kNx; ++ix) {
      for (int iy = 0; iy < kNy; ++iy) {
        const int a = CategoryAt(ix, iy), b = CategoryAt(ix + 1, iy);
        if (a < 0 || b < 0 || a == b) continue;
        const double edge = 0.5 * (std::log10(data.x[ix]) + std::log10(data.x[ix + 1]));
        const double px = frame.x + frame.width * (edge - lx0) / (lx1 - lx0);
        const double py = frame.y + frame.height * (data.y[iy] - y0) / (y1 - y0);
        const testing::PixelPoint at = testing::ToPixel(px, py, o.dpi, image.height);
        const auto& fills = style == figure::StyleName::kPaper ? paper : color;
        const int row = int(std::lround(at.y));
        EXPECT_TRUE(testing::Near(image.Pixel(int(std::floor(at.x)) - 2, row), fills[a], 2))
            << ix << "," << iy;
        EXPECT_TRUE(testing::Near(image.Pixel(int(std::ceil(at.x)) + 2, row), fills[b], 2))
            << ix << "," << iy;
        ++edges;
      }
    }
    EXPECT_GT(edges, 5);
  }
}

TEST(AtlasFigure, CellEdgesLieHalfwayBetweenGridValues) {
  const std::vector<double> linear = CellEdges({0.0, 1.0, 3.0}, false);
  const std::vector<double> expected_linear = {-0.5, 0.5, 2.0, 4.0};
  ASSERT_EQ(linear.size(), expected_linear.size());
  for (std::size_t i = 0; i < linear.size(); ++i) EXPECT_NEAR(linear[i], expected_linear[i], 1e-12);
  // On a log axis halfway in log10: 10^-0.5, 10^0.5, 10^1.5 (between 10 and 100), 10^2.5.
  const std::vector<double> log = CellEdges({1.0, 10.0, 100.0}, true);
  const std::vector<double> expected_log = {std::sqrt(0.1), std::sqrt(10.0), std::sqrt(1000.0),
                                            std::sqrt(1e5)};
  ASSERT_EQ(log.size(), expected_log.size());
  for (std::size_t i = 0; i < log.size(); ++i) EXPECT_NEAR(log[i], expected_log[i], 1e-12 * log[i]);
  EXPECT_THROW(CellEdges({1.0}, false), InputError);
  EXPECT_THROW(CellEdges({0.0, 1.0}, true), InputError);
}

// Categories beyond the style's distinct fills: hatched fills, then a note that fills repeat.
TEST(AtlasFigure, ManyCategoriesAreHatchedAndANoteSaysWhenFillsRepeat) {
  AtlasMapData data;
  data.x = {1.0, 2.0, 3.0, 4.0};
  data.y = {1.0, 2.0, 3.0, 4.0};
  for (int i = 0; i < 16; ++i) {
    data.category.push_back(i);
    data.categories.push_back("c" + std::to_string(i));
  }
  const figure::Figure f = AtlasMapFigure(data);
  int hatches = 0;
  for (const figure::Item& item : f.items)
    if (const auto* line = std::get_if<figure::Polyline>(&item))
      hatches += line->id == "cell hatch";
  // Paper: categories 5–14 are hatched once, 15 repeats category 0 (unhatched).
  EXPECT_EQ(hatches, 10);
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_NE(f.notes.front().find("16 categories"), std::string::npos) << f.notes.front();
  ExpectCleanLayout(f, "16 categories", true);
  MaybeWritePng(f, "map_16_categories.png");
}

TEST(AtlasFigure, BadDataAreInputErrors) {
  EXPECT_THROW(AtlasCurveFigure({}), InputError);  // nothing to plot
  AtlasCurveData curves = FoldCurves();
  curves.series[0].branches[0][3].y() = kNaN;
  try {
    AtlasCurveFigure(curves);
    ADD_FAILURE() << "a NaN point was drawn";
  } catch (const InputError& e) {  // the message names the point
    EXPECT_NE(std::string(e.what()).find("series 0 (\"stable speed\") branch 0 point 3"),
              std::string::npos)
        << e.what();
  }
  curves = FoldCurves();
  curves.x_log = true;  // the branches start at x = 0
  EXPECT_THROW(AtlasCurveFigure(curves), InputError);
  curves = FoldCurves();
  curves.y_log = true;  // the unstable branch reaches y < 0
  EXPECT_THROW(AtlasCurveFigure(curves), InputError);
  AtlasFigureOptions tiny;
  tiny.width_in = tiny.height_in = 0.5;
  EXPECT_THROW(AtlasCurveFigure(FoldCurves(), tiny), InputError);

  const auto map_throws = [](const std::function<void(AtlasMapData&)>& spoil) {
    AtlasMapData data = ThreeCategoryMap();
    spoil(data);
    EXPECT_THROW(AtlasMapFigure(data), InputError);
  };
  map_throws([](AtlasMapData& d) { d.category.pop_back(); });      // sizes differ
  map_throws([](AtlasMapData& d) { std::swap(d.y[2], d.y[3]); });  // not ascending
  map_throws([](AtlasMapData& d) { d.y[3] = d.y[2]; });            // repeated value
  map_throws([](AtlasMapData& d) { d.x[0] = 0.0; });               // 0 on the log axis
  map_throws([](AtlasMapData& d) { d.x[4] = kNaN; });              // non-finite grid
  map_throws([](AtlasMapData& d) { d.category[5] = 3; });          // no such category
  map_throws([](AtlasMapData& d) { d.category[5] = -2; });
  map_throws([](AtlasMapData& d) { d.categories.clear(); });  // nothing to name
  map_throws([](AtlasMapData& d) { d.boundary.emplace_back(kNaN, 1.0); });
  map_throws([](AtlasMapData& d) { d.boundary.emplace_back(-1.0, 1.0); });  // log x axis
  map_throws([](AtlasMapData& d) {                                          // one value per axis
    d.y = {0.0};
    d.category.resize(d.x.size());
  });
}

}  // namespace
}  // namespace gyrophase::plot
