// Render tests of the portrait figure of the built-in default scene (both figure-eights, seam
// orbits, four centres). Expected pixel positions come from the projection formulas of figure.h
// written out in figure_render_test_util.h, never from the builder. Figures are small (3 in at
// 100 dpi, 300 px) to keep the tests quick.
#include "plot/portrait_figure.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "figure_render_test_util.h"
#include "io/png.h"
#include "io/scene_file.h"
#include "pipeline/scene_energy.h"
#include "plot/plot_axes.h"
#include "plot/portrait_layout.h"

namespace gyrophase::plot {
namespace {

using testing::BlobNear;
using testing::Camera3;
using testing::PixelPoint;
using testing::ProjectToPixel;
using testing::RendererFor;

constexpr double kSizeIn = 3.0;
constexpr double kDpi = 100.0;
constexpr int kSizePx = 300;

const Portrait& DefaultPortrait(int orbits_per_family) {
  static std::map<int, Portrait> cache;
  auto it = cache.find(orbits_per_family);
  if (it == cache.end()) {
    PortraitOptions options;
    options.orbits_per_family = orbits_per_family;
    it = cache
             .emplace(orbits_per_family,
                      TracePortrait(EnergyFromScene(LoadScene(std::nullopt)), options))
             .first;
  }
  return it->second;
}

// `legend` false for the tests of the sphere's geometry (nothing but the figure's own content
// around the sphere).
PortraitFigureOptions SmallOptions(figure::StyleName style, bool legend = true) {
  PortraitFigureOptions options;
  options.style = figure::MakeStyle(style);
  options.legend = legend;
  options.width_in = options.height_in = kSizeIn;
  options.dpi = kDpi;
  return options;
}

// The projection of the figure's view at the default camera: the layout chooses the viewport
// (portrait_layout.h); the angles and the half extent are the figure's contract.
Camera3 DefaultCamera(const figure::Figure& figure) {
  return Camera3(kPortraitAzimuthDeg, kPortraitElevationDeg, figure.views.at(0).viewport,
                 kPortraitHalfExtent);
}

figure::Image Render(const figure::Figure& figure,
                     render::Backend backend = render::Backend::kOsmesa) {
  return RendererFor(backend).Render(figure);
}

TEST(PortraitFigure, DefaultSceneHasEveryClassOfTheNotedFigure) {
  // The figure is only as good as its input: the default scene must give the paper's Fig. 2.
  const Portrait& p = DefaultPortrait(2);
  EXPECT_EQ(p.equilibria.centres, 4);
  EXPECT_EQ(p.equilibria.saddles, 2);
  ASSERT_EQ(p.separatrices.size(), 2u);
  for (const Separatrix& s : p.separatrices) EXPECT_TRUE(s.homoclinic);
  EXPECT_TRUE(std::any_of(p.orbits.begin(), p.orbits.end(),
                          [](const Orbit& o) { return o.orbit_class == OrbitClass::kSeam; }));
}

TEST(PortraitFigure, SphereSilhouetteHasTheProjectedRadiusAndCentre) {
  const PortraitFigureOptions options = SmallOptions(figure::StyleName::kColor, false);
  const figure::Image image = Render(PortraitFigure(DefaultPortrait(2), options));
  ASSERT_EQ(image.width, kSizePx);
  ASSERT_EQ(image.height, kSizePx);
  const Camera3 camera = DefaultCamera(PortraitFigure(DefaultPortrait(2), options));
  const double px_per_pt = kDpi / 72.0;
  const PixelPoint centre = ProjectToPixel(camera, Eigen::Vector3d::Zero(), kDpi, kSizePx);
  // The outline is centred on the silhouette: its outer edge is at R + w/2.
  const double radius = camera.s_pt * px_per_pt;
  const double outer = radius + 0.5 * options.style.portrait.sphere_outline.width_pt * px_per_pt;
  // Along rays from outside inward, the first place where the (bilinearly interpolated) red
  // channel has fallen half-way from the white background toward the outline's ink is the
  // outline's outer edge (50 % coverage). Rays that meet an axis arrow, a label or the legend
  // first are outliers, removed by their distance from the median.
  const double ink = 255.0 * options.style.portrait.sphere_outline.color.r;
  const double half_way = 0.5 * (255.0 + ink);
  const auto red = [&](double x, double y) {
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    const auto at = [&](int i, int j) { return double(image.Pixel(i, j)[0]); };
    return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
           fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
  };
  std::vector<Eigen::Vector2d> edge;
  std::vector<double> radii;
  for (int k = 0; k < 720; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 720.0;
    for (double r = outer + 6.0; r > outer - 6.0; r -= 0.02) {
      const double x = centre.x + r * std::cos(a), y = centre.y + r * std::sin(a);
      // The sphere may come within the page padding (3 pt) of an edge: samples off the image
      // (and its last row and column, which the bilinear read needs beyond) are skipped.
      if (x < 0.0 || y < 0.0 || x >= image.width - 1.0 || y >= image.height - 1.0) continue;
      if (red(x, y) < half_way) {
        edge.emplace_back(x, y);
        radii.push_back(r);
        break;
      }
    }
  }
  ASSERT_GT(edge.size(), 600u);
  std::vector<double> sorted = radii;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  // Kåsa circle fit to the inliers: x² + y² = 2ax + 2by + c.
  Eigen::MatrixXd A(0, 3);
  Eigen::VectorXd rhs(0);
  std::vector<Eigen::Vector2d> inliers;
  for (std::size_t i = 0; i < edge.size(); ++i)
    if (std::abs(radii[i] - median) < 1.0) inliers.push_back(edge[i]);
  // The axis stubs, their labels and curves running along the limb spoil a few rays only.
  ASSERT_GT(inliers.size(), 600u);
  A.resize(static_cast<Eigen::Index>(inliers.size()), 3);
  rhs.resize(static_cast<Eigen::Index>(inliers.size()));
  for (std::size_t i = 0; i < inliers.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    A.row(row) << 2 * inliers[i].x(), 2 * inliers[i].y(), 1.0;
    rhs(row) = inliers[i].squaredNorm();
  }
  const Eigen::Vector3d fit = A.colPivHouseholderQr().solve(rhs);
  const double fit_radius = std::sqrt(fit(2) + fit(0) * fit(0) + fit(1) * fit(1));
  // Tolerances: the 50 % crossing of an anti-aliased edge (4x MSAA, supersampled) sits on the
  // geometric edge to ~0.1 px, 8-bit quantisation adds 1/221 of the 1 px ramp, and the fit
  // averages ~700 rays; 0.3 px in radius and 0.2 px in centre leave margin, while a wrong
  // scale (half extent) or a shifted viewport would miss by whole pixels.
  constexpr double kRadiusTolerancePx = 0.3;
  constexpr double kCentreTolerancePx = 0.2;
  EXPECT_NEAR(fit_radius, outer, kRadiusTolerancePx);
  EXPECT_NEAR(fit(0), centre.x, kCentreTolerancePx);
  EXPECT_NEAR(fit(1), centre.y, kCentreTolerancePx);
}

TEST(PortraitFigure, EachEquilibriumMarkerIsDrawnAtItsProjectedPosition) {
  // Markers in colours that occur nowhere else (near side magenta, far side cyan, opaque), and
  // the same figure with invisible markers: per pixel, the marker's coverage a follows from
  // compositing, pixel = under + a·(colour − under), so the coverage-weighted centroid locates
  // the marker to a fraction of a pixel whatever lies beneath it.
  const figure::Rgba near_color = figure::Rgb8(255, 0, 255), far_color = figure::Rgb8(0, 255, 255);
  const auto painted = [&](double alpha) {
    PortraitFigureOptions o = SmallOptions(figure::StyleName::kColor, false);
    for (figure::MarkerLook* look :
         {&o.style.portrait.minimum, &o.style.portrait.maximum, &o.style.portrait.saddle}) {
      look->front.fill = look->front.edge = figure::WithAlpha(near_color, alpha);
      look->behind->fill = look->behind->edge = figure::WithAlpha(far_color, alpha);
    }
    return o;
  };
  const PortraitFigureOptions options = painted(1.0), hidden = painted(0.0);
  const Portrait& portrait = DefaultPortrait(2);
  const figure::Image image = Render(PortraitFigure(portrait, options));
  const figure::Image under = Render(PortraitFigure(portrait, hidden));
  const Camera3 camera = DefaultCamera(PortraitFigure(portrait, options));
  int checked = 0;
  for (const Equilibrium& e : portrait.equilibria.equilibria) {
    const PixelPoint expected = ProjectToPixel(camera, e.n, kDpi, kSizePx);
    const bool near_side = camera.Depth(e.n) > 0.0;
    const figure::Rgba c = near_side ? near_color : far_color;
    const double window = 12.0;  // px: holds a whole marker (at most 4.6 pt = 6.4 px)
    double mass = 0.0, sx = 0.0, sy = 0.0;
    // The window within the image (a marker may lie near the page's edge).
    for (int y = std::max(0, int(expected.y - window));
         y <= std::min(kSizePx - 1, int(expected.y + window)); ++y) {
      for (int x = std::max(0, int(expected.x - window));
           x <= std::min(kSizePx - 1, int(expected.x + window)); ++x) {
        const double a = testing::CoverageOf(image.Pixel(x, y), c, under.Pixel(x, y));
        mass += a;
        sx += a * x;
        sy += a * y;
      }
    }
    ASSERT_GT(mass, 8.0) << ToString(e.type) << " at " << e.n.transpose();
    // Circles and squares are centrally symmetric, so the centroid of coverage is their centre;
    // 8-bit rounding of ~20 edge pixels moves it by a few hundredths of a pixel. A marker off
    // by one pixel, or projected with a wrong camera, fails.
    constexpr double kMarkerCentreTolerancePx = 0.15;
    EXPECT_NEAR(sx / mass, expected.x, kMarkerCentreTolerancePx) << ToString(e.type);
    EXPECT_NEAR(sy / mass, expected.y, kMarkerCentreTolerancePx) << ToString(e.type);
    // Drawn in its side's colour: the other side's colour is not there.
    const figure::Rgba other = near_side ? far_color : near_color;
    EXPECT_EQ(BlobNear(image, expected, window, other, 40).count, 0) << ToString(e.type);
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

TEST(PortraitFigure, SeamOrbitShowsOnTheNearAndTheFarSide) {
  PortraitFigureOptions options = SmallOptions(figure::StyleName::kColor, false);
  const figure::Rgba near_color = figure::Rgb8(255, 0, 0), far_color = figure::Rgb8(0, 0, 255);
  options.style.portrait.seam = {figure::Stroke{near_color, 1.5, {}, 0.0},
                                 figure::Stroke{far_color, 1.5, {}, 0.0}};
  options.class_labels = false;
  const Portrait& portrait = DefaultPortrait(1);
  const figure::Image image = Render(PortraitFigure(portrait, options));
  const Camera3 camera = DefaultCamera(PortraitFigure(portrait, options));
  int near_total = 0, near_hits = 0, far_total = 0, far_hits = 0;
  for (const Orbit& orbit : portrait.orbits) {
    if (orbit.orbit_class != OrbitClass::kSeam) continue;
    for (const Eigen::Vector3d& n : orbit.points) {
      // Points clearly on one side (|depth| > 0.2), so that the stroke's width cannot reach
      // across the silhouette.
      const double depth = camera.Depth(n);
      if (std::abs(depth) < 0.2) continue;
      const PixelPoint p = ProjectToPixel(camera, n, kDpi, kSizePx);
      const std::uint8_t* pixel = image.Pixel(int(std::lround(p.x)), int(std::lround(p.y)));
      (depth > 0 ? near_total : far_total) += 1;
      (depth > 0 ? near_hits : far_hits) +=
          testing::Near(pixel, depth > 0 ? near_color : far_color, 60);
    }
  }
  ASSERT_GT(near_total, 20);
  ASSERT_GT(far_total, 20);
  // Later items (separatrices, arrows, markers, other orbits' near sides over the far side)
  // cover the seam where they cross it: a few per cent of its samples; require 80 % and 60 %.
  constexpr double kNearVisible = 0.8, kFarVisible = 0.6;
  EXPECT_GT(near_hits, kNearVisible * near_total) << near_hits << " of " << near_total;
  EXPECT_GT(far_hits, kFarVisible * far_total) << far_hits << " of " << far_total;
}

TEST(PortraitFigure, BackgroundIsTheStylesColour) {
  for (figure::StyleName name : {figure::StyleName::kPaper, figure::StyleName::kColor}) {
    PortraitFigureOptions options = SmallOptions(name);
    const figure::Image image = Render(PortraitFigure(DefaultPortrait(1), options));
    const figure::Rgba bg = options.style.background;
    // The bottom corners hold nothing but the page.
    for (auto [x, y] :
         {std::pair{0, kSizePx - 1}, {kSizePx - 1, kSizePx - 1}, {kSizePx / 2, kSizePx - 1}}) {
      const std::uint8_t* p = image.Pixel(x, y);
      EXPECT_EQ(p[0], std::lround(255 * bg.r)) << ToString(name);
      EXPECT_EQ(p[1], std::lround(255 * bg.g)) << ToString(name);
      EXPECT_EQ(p[2], std::lround(255 * bg.b)) << ToString(name);
      EXPECT_EQ(p[3], 255);
    }
  }
}

TEST(PortraitFigure, LegendIsInTheTopCornersOutsideTheSphere) {
  const PortraitFigureOptions options = SmallOptions(figure::StyleName::kColor);
  const figure::Image image = Render(PortraitFigure(DefaultPortrait(1), options));
  const Camera3 camera = DefaultCamera(PortraitFigure(DefaultPortrait(1), options));
  const PixelPoint centre = ProjectToPixel(camera, Eigen::Vector3d::Zero(), kDpi, kSizePx);
  const double radius_px = camera.s_pt * kDpi / 72.0;
  const figure::PortraitLook& look = options.style.portrait;
  // Rows of the curve legend (top left): separatrix, about a minimum, about a maximum, seam.
  const double row_pt = 1.35 * options.style.text.tick_label_pt;
  const figure::Rgba samples[] = {look.separatrix.front.color, look.about_min.front.color,
                                  look.about_max.front.color, look.seam.front.color};
  const double page_pt = 72.0 * kSizeIn;
  for (std::size_t i = 0; i < std::size(samples); ++i) {
    const double y_pt = page_pt - kLegendMarginPt - row_pt * (static_cast<double>(i) + 0.5);
    const PixelPoint sample =
        testing::ToPixel(kLegendMarginPt + 0.5 * kLegendSampleWidthPt, y_pt, kDpi, kSizePx);
    // The sample's colour composited over the legend's background box with coverage >= 0.6
    // somewhere on it (0.8 pt lines are ~1.1 px wide, so no pixel need be pure).
    double coverage = 0.0;
    for (int dx = -4; dx <= 4; ++dx) {
      for (int dy = -2; dy <= 2; ++dy) {
        coverage = std::max(coverage,
                            testing::CoverageOf(image.Pixel(int(sample.x) + dx, int(sample.y) + dy),
                                                samples[i], options.style.background));
      }
    }
    EXPECT_GT(coverage, 0.6) << "legend row " << i;
    // Its text: dark glyph pixels to the right of the sample.
    int dark = 0, on_sphere = 0;
    const PixelPoint text =
        testing::ToPixel(kLegendMarginPt + kLegendSampleWidthPt + 4.0, y_pt, kDpi, kSizePx);
    for (int x = int(text.x); x < int(text.x) + 60; ++x) {
      for (int y = int(text.y) - 4; y <= int(text.y) + 4; ++y) {
        const std::uint8_t* p = image.Pixel(x, y);
        const bool glyph = p[0] < 128 && p[1] < 128 && p[2] < 128;
        dark += glyph;
        on_sphere += glyph && std::hypot(x - centre.x, y - centre.y) < radius_px;
      }
    }
    EXPECT_GT(dark, 15) << "legend row " << i;
    EXPECT_EQ(on_sphere, 0) << "legend row " << i << " covers the sphere";
  }
  // The equilibrium legend (top right): a filled disc (the minimum) in its first row.
  const double y_pt = page_pt - kLegendMarginPt - 0.5 * row_pt;
  int dark = 0;
  for (int x = kSizePx / 2; x < kSizePx; ++x) {
    const PixelPoint p = testing::ToPixel(0.0, y_pt, kDpi, kSizePx);
    const std::uint8_t* pixel = image.Pixel(x, int(std::lround(p.y)));
    dark += pixel[0] < 128;
  }
  EXPECT_GT(dark, 20);
}

// On pages too small for the legends in the top corners beside the sphere (below ~2.8 in
// square, or narrow), the legends keep to the top of the page and the view moves below them:
// no legend text may touch the sphere's silhouette, leave the page or overlap another, and the
// view keeps at least 60 % of the page height. On pages too small even for that (the default
// scene's legends need a band of ~37 pt side by side, ~75 pt stacked) the legend is left out,
// the view is the whole page and the figure's notes say so. The silhouette is recomputed from
// figure.h's projection (a disc of radius min(Wv, Hv)/(2 · half extent) about the viewport's
// centre), the text boxes from the glyph advances and the font size: 1.2 em tall about the
// vertically centred anchor, which holds DejaVu's capitals and descenders (ascender 0.93 em,
// descender 0.24 em, so ±0.58 em about their middle).
TEST(PortraitFigure, LegendNeverCoversTheSphereOnSmallPages) {
  const figure::FontSet fonts;
  const std::vector<std::string> legend_texts = {"separatrix (1)", "about a centre (2)",
                                                 "seam orbit (3)", "minimum of U₂",
                                                 "maximum of U₂",  "saddle"};
  struct Case {
    double width_in, height_in;
    bool legend_fits;
  };
  for (const Case page :
       {Case{2.4, 2.4, true}, Case{2.5, 2.5, true}, Case{2.0, 3.5, true}, Case{3.5, 2.0, true},
        Case{3.0, 3.0, true}, Case{2.0, 2.0, false}, Case{1.5, 1.5, false}}) {
    PortraitFigureOptions options = SmallOptions(figure::StyleName::kPaper);
    options.width_in = page.width_in;
    options.height_in = page.height_in;
    const figure::Figure figure = PortraitFigure(DefaultPortrait(1), options);
    const double W = 72.0 * page.width_in, H = 72.0 * page.height_in;
    const std::string where =
        std::to_string(page.width_in) + " x " + std::to_string(page.height_in) + " in";
    ASSERT_EQ(figure.views.size(), 1u);
    const figure::Rect& viewport = figure.views[0].viewport;
    PortraitFigureOptions bare = options;
    bare.legend = false;
    const figure::Rect alone = PortraitFigure(DefaultPortrait(1), bare).views[0].viewport;
    // The legend costs the sphere at most 30 % of its size (kMinLegendScale), else it is left
    // out and the view is the one without a legend.
    EXPECT_GE(viewport.height, kMinLegendScale * alone.height - 1e-9) << where;
    EXPECT_EQ(figure.notes.empty(), page.legend_fits) << where;
    if (!page.legend_fits) {
      EXPECT_DOUBLE_EQ(viewport.height, alone.height) << where;
    }
    const double cx = viewport.x + 0.5 * viewport.width, cy = viewport.y + 0.5 * viewport.height;
    const double radius = std::min(viewport.width, viewport.height) / (2.0 * kPortraitHalfExtent);
    EXPECT_GE(cx - radius, 0.0) << where;
    EXPECT_LE(cx + radius, W) << where;
    EXPECT_GE(cy - radius, 0.0) << where;
    EXPECT_LE(cy + radius, H) << where;
    std::vector<figure::Rect> boxes;
    for (const figure::Item& item : figure.items) {
      const figure::Text* text = std::get_if<figure::Text>(&item);
      if (!text || text->view != figure::kPageFrame ||
          std::find(legend_texts.begin(), legend_texts.end(), text->utf8) == legend_texts.end())
        continue;
      ASSERT_EQ(text->halign, figure::HAlign::kLeft);
      ASSERT_EQ(text->valign, figure::VAlign::kMiddle);
      const double width = TextWidthPt(fonts, text->font, text->utf8, text->size_pt);
      const figure::Rect box{text->anchor.x(), text->anchor.y() - 0.6 * text->size_pt, width,
                             1.2 * text->size_pt};
      const double nx = std::clamp(cx, box.x, box.x + box.width);
      const double ny = std::clamp(cy, box.y, box.y + box.height);
      EXPECT_GT(std::hypot(nx - cx, ny - cy), radius) << where << ": '" << text->utf8 << "'";
      EXPECT_GE(box.x, 0.0) << where << ": '" << text->utf8 << "'";
      EXPECT_LE(box.x + box.width, W) << where << ": '" << text->utf8 << "'";
      EXPECT_LE(box.y + box.height, H) << where << ": '" << text->utf8 << "'";
      for (const figure::Rect& other : boxes) {
        const bool apart = box.x + box.width <= other.x || other.x + other.width <= box.x ||
                           box.y + box.height <= other.y || other.y + other.height <= box.y;
        EXPECT_TRUE(apart) << where << ": '" << text->utf8 << "' overlaps another entry";
      }
      boxes.push_back(box);
    }
    EXPECT_EQ(boxes.size(), page.legend_fits ? legend_texts.size() : 0u) << where;
  }
}

// The legend's class numbers "(1)", "(2)", "(3)" name the labels on the figure: without the
// labels (--no-labels) the legend does not mention them.
TEST(PortraitFigure, LegendNumbersTheClassesOnlyWhenTheLabelsAreDrawn) {
  for (bool labels : {true, false}) {
    PortraitFigureOptions options = SmallOptions(figure::StyleName::kPaper);
    options.class_labels = labels;
    options.width_in = options.height_in = 3.5;
    const figure::Figure figure = PortraitFigure(DefaultPortrait(1), options);
    std::vector<std::string> texts;
    for (const figure::Item& item : figure.items)
      if (const figure::Text* text = std::get_if<figure::Text>(&item)) texts.push_back(text->utf8);
    const auto has = [&](const std::string& t) {
      return std::find(texts.begin(), texts.end(), t) != texts.end();
    };
    EXPECT_EQ(has("separatrix (1)"), labels);
    EXPECT_EQ(has("seam orbit (3)"), labels);
    EXPECT_EQ(has("separatrix"), !labels);
    EXPECT_EQ(has("seam orbit"), !labels);
    EXPECT_EQ(has("1"), labels);  // the label itself
  }
}

TEST(PortraitFigure, OsmesaAndEglGiveIdenticalPixels) {
  const figure::Figure figure =
      PortraitFigure(DefaultPortrait(2), SmallOptions(figure::StyleName::kColor));
  EXPECT_TRUE(Render(figure, render::Backend::kOsmesa) == Render(figure, render::Backend::kEgl));
}

TEST(PortraitFigure, TwoRunsGiveIdenticalPixels) {
  // Built twice from the same portrait, and rendered with another figure in between.
  const Portrait& portrait = DefaultPortrait(2);
  const figure::Image first =
      Render(PortraitFigure(portrait, SmallOptions(figure::StyleName::kPaper)));
  Render(PortraitFigure(portrait, SmallOptions(figure::StyleName::kColor)));
  EXPECT_TRUE(first == Render(PortraitFigure(portrait, SmallOptions(figure::StyleName::kPaper))));
}

TEST(PortraitFigure, PngDecodesToTheRenderedPixels) {
  const figure::Image image =
      Render(PortraitFigure(DefaultPortrait(2), SmallOptions(figure::StyleName::kColor)));
  const std::string path =
      (std::filesystem::path(::testing::TempDir()) / "portrait_figure.png").string();
  const std::vector<io::PngText> text = {{"Software", "gyrophase"}, {"gyrophase figure", "test"}};
  io::WritePng(path, image, text);
  const io::DecodedPng decoded = io::ReadPng(path);
  EXPECT_TRUE(decoded.image == image);
  EXPECT_EQ(decoded.text, text);
}

TEST(PortraitFigure, LinesAndTextScaleWithDpi) {
  // The same page at 100 and 200 dpi: twice the pixels each way, and the ink covers four
  // times the pixel area (the look is resolution independent) up to anti-aliasing of edges.
  PortraitFigureOptions options = SmallOptions(figure::StyleName::kPaper);
  options.width_in = options.height_in = 1.5;
  const auto ink = [](const figure::Image& image) {
    double sum = 0.0;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) sum += (255.0 - image.rgba[i]) / 255.0;
    return sum;
  };
  const figure::Image low = Render(PortraitFigure(DefaultPortrait(1), options));
  options.dpi = 2 * kDpi;
  const figure::Image high = Render(PortraitFigure(DefaultPortrait(1), options));
  ASSERT_EQ(high.width, 2 * low.width);
  // Coverage is conserved by anti-aliasing; the tolerance covers glyph hinting-free raster
  // differences and the finer tessellation at 200 dpi (measured ~1 %).
  constexpr double kInkRatioTolerance = 0.05;
  EXPECT_NEAR(ink(high) / ink(low), 4.0, 4.0 * kInkRatioTolerance);
}

}  // namespace
}  // namespace gyrophase::plot
