// Unit tests of the render budget (render/render_budget.h): pure CPU, no GL context. Each
// expected value is derived by hand from the rules stated in the header. The inputs are chosen
// so that the arithmetic is exact in binary floating point (72 and 144 dpi give 1 and 2 px per
// pt; widths are sums of powers of two), so values are compared exactly; the one case at
// 300 dpi names its tolerance.
#include "render/render_budget.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "model/error.h"

namespace gyrophase::render {
namespace {

using figure::Figure;
using figure::Point;

constexpr std::size_t kMiB = std::size_t{1} << 20;

Figure Page(double width_in, double height_in, double dpi) {
  Figure figure;
  figure.page.width_in = width_in;
  figure.page.height_in = height_in;
  figure.page.dpi = dpi;
  return figure;
}

void AddLine(Figure& figure, double width_pt) {
  figure::Polyline line;
  line.points = {Point(0.0, 0.0, 0.0), Point(10.0, 10.0, 0.0)};
  line.stroke.width_pt = width_pt;
  figure.items.emplace_back(line);
}

RenderOptions Options(int supersample, std::size_t max_framebuffer_mib, int msaa_samples = 4) {
  RenderOptions options;
  options.msaa_samples = msaa_samples;
  options.supersample = supersample;
  options.max_framebuffer_mib = max_framebuffer_mib;
  return options;
}

TEST(RenderBudget, PagePixelsRoundsEachSideToTheNearestPixel) {
  const PixelSize a = PagePixels({1.5, 0.5, 300.0});  // 450 × 150 exactly
  EXPECT_EQ(a.width, 450);
  EXPECT_EQ(a.height, 150);
  const PixelSize b = PagePixels({0.5, 0.25, 5.0});  // 2.5 -> 3 (half away from zero), 1.25 -> 1
  EXPECT_EQ(b.width, 3);
  EXPECT_EQ(b.height, 1);
}

// T · (8 · samples · pairs + 8) + P · (supersample > 1 ? 12 : 8), P page and T target pixels.
TEST(RenderBudget, FramebufferBytesCountsEachBufferPerPixel) {
  // P = T = 40000: 40000 · (8·4 + 8) + 40000 · 8 = 1 600 000 + 320 000.
  EXPECT_EQ(FramebufferBytes({200, 200}, 4, 1), 1'920'000u);
  // With the layer's pair: 40000 · (8·4·2 + 8) + 320 000 = 2 880 000 + 320 000.
  EXPECT_EQ(FramebufferBytes({200, 200}, 4, 1, true), 3'200'000u);
  // P = 5000, T = 45000: 45000 · (8·2 + 8) + 5000 · 12 = 1 080 000 + 60 000.
  EXPECT_EQ(FramebufferBytes({100, 50}, 2, 3), 1'140'000u);
  // 45000 · (8·2·2 + 8) + 60 000 = 1 800 000 + 60 000.
  EXPECT_EQ(FramebufferBytes({100, 50}, 2, 3, true), 1'860'000u);
  // One pixel, no MSAA, no supersampling: 1 · (8 + 8) + 1 · 8.
  EXPECT_EQ(FramebufferBytes({1, 1}, 1, 1), 24u);
  // The default options' example (RenderOptions): 7 in × 600 dpi = 4200 px square at
  // supersample 1, 17 640 000 · 48 bytes ≈ 807.5 MiB, under the default 1024 MiB.
  EXPECT_EQ(FramebufferBytes({4200, 4200}, 4, 1), 846'720'000u);
  EXPECT_LE(FramebufferBytes({4200, 4200}, 4, 1), RenderOptions{}.max_framebuffer_mib * kMiB);
}

TEST(RenderBudget, ThinnestStrokeIsTheNarrowestPositiveWidthInPagePixels) {
  Figure figure = Page(1.0, 1.0, 144.0);  // 2 px per pt
  EXPECT_EQ(ThinnestStrokePx(figure), INFINITY);
  figure::Text text;
  text.utf8 = "no stroke";
  figure.items.emplace_back(text);
  figure::MarkerSet dots;  // a marker's size is no stroke; its edge of width 0 is none either
  dots.positions = {Point::Zero()};
  dots.style.size_pt = 0.125;
  dots.style.edge_width_pt = 0.0;
  figure.items.emplace_back(dots);
  EXPECT_EQ(ThinnestStrokePx(figure), INFINITY);

  AddLine(figure, 1.5);  // 3 px
  EXPECT_EQ(ThinnestStrokePx(figure), 3.0);
  figure::Sphere sphere;
  sphere.outline = figure::Stroke{};
  sphere.outline->width_pt = 1.25;  // 2.5 px
  figure.items.emplace_back(sphere);
  EXPECT_EQ(ThinnestStrokePx(figure), 2.5);
  figure::Polyline hidden;
  hidden.points = {Point::Zero(), Point::UnitX()};
  hidden.stroke.width_pt = 2.0;
  hidden.behind = figure::Stroke{};
  hidden.behind->width_pt = 0.75;  // 1.5 px
  figure.items.emplace_back(hidden);
  EXPECT_EQ(ThinnestStrokePx(figure), 1.5);
  figure::MarkerSet edged;
  edged.positions = {Point::Zero()};
  edged.style.edge_width_pt = 0.25;  // 0.5 px
  figure.items.emplace_back(edged);
  EXPECT_EQ(ThinnestStrokePx(figure), 0.5);
  AddLine(figure, 0.0);  // zero width: not a stroke
  EXPECT_EQ(ThinnestStrokePx(figure), 0.5);
}

TEST(RenderBudget, ThinnestStrokeScalesWithTheDpi) {
  // 0.3 pt at 300 dpi = 0.3 · 300 / 72 = 1.25 px. 0.3 and 300 / 72 are not exact in binary;
  // their product is within a few ulps (~1e-16) of 1.25, and kProductTolerancePx leaves a
  // wide margin while staying far below any difference in width the factor rule could see.
  constexpr double kProductTolerancePx = 1e-12;
  Figure figure = Page(1.0, 1.0, 300.0);
  AddLine(figure, 0.3);
  EXPECT_NEAR(ThinnestStrokePx(figure), 1.25, kProductTolerancePx);
}

// factor = clamp(ceil(2 px / thinnest), 1, 4); 1 without strokes. 72 dpi: 1 px per pt.
TEST(RenderBudget, AutoSupersampleIsTheSmallestFactorThatDrawsTheThinnestStrokeTwoPixelsWide) {
  const struct {
    double width_pt;
    int factor;
  } cases[] = {
      {4.0, 1},   // ceil(0.5) = 1
      {2.0, 1},   // ceil(1) = 1: already 2 px
      {1.5, 2},   // ceil(1.33) = 2
      {1.0, 2},   // ceil(2) = 2
      {0.75, 3},  // ceil(2.67) = 3
      {0.5, 4},   // ceil(4) = 4
      {0.25, 4},  // ceil(8) = 8, clamped to 4
  };
  for (const auto& c : cases) {
    Figure figure = Page(1.0, 1.0, 72.0);
    AddLine(figure, c.width_pt);
    EXPECT_EQ(PlanRender(figure, {}).supersample, c.factor) << c.width_pt << " pt";
    // The rule's promise: the factor draws the stroke at least 2 px wide, one less would not
    // (unless clamped at 1 or 4).
    const double px = c.width_pt * c.factor;
    if (c.factor < kMaxSupersample) {
      EXPECT_GE(px, kAutoSupersampleStrokePx) << c.width_pt << " pt";
    }
    if (c.factor > 1) {
      EXPECT_LT(c.width_pt * (c.factor - 1), kAutoSupersampleStrokePx) << c.width_pt << " pt";
    }
  }
  EXPECT_EQ(PlanRender(Page(1.0, 1.0, 72.0), {}).supersample, 1);  // no stroke
  Figure doubled = Page(1.0, 1.0, 144.0);  // 0.5 pt at 2 px per pt = 1 px -> 2
  AddLine(doubled, 0.5);
  EXPECT_EQ(PlanRender(doubled, {}).supersample, 2);
}

// 100 × 100 px (1 in at 100 dpi); a 0.25 pt line is 0.35 px, so auto asks for ceil(5.8) -> 4.
// Bytes at 4× MSAA: supersample 4: 160 000 · 40 + 10 000 · 12 = 6 520 000;
// 3: 90 000 · 40 + 120 000 = 3 720 000; 2: 40 000 · 40 + 120 000 = 1 720 000;
// 1: 10 000 · 40 + 10 000 · 8 = 480 000.
TEST(RenderBudget, AutoSupersampleIsLoweredUntilTheFramebuffersFit) {
  Figure figure = Page(1.0, 1.0, 100.0);
  AddLine(figure, 0.25);
  EXPECT_EQ(PlanRender(figure, Options(0, 7)).supersample, 4);  // 7 MiB = 7 340 032
  EXPECT_EQ(PlanRender(figure, Options(0, 6)).supersample, 3);  // 6 MiB = 6 291 456
  EXPECT_EQ(PlanRender(figure, Options(0, 3)).supersample, 2);  // 3 MiB = 3 145 728
  EXPECT_EQ(PlanRender(figure, Options(0, 1)).supersample, 1);  // 1 MiB = 1 048 576
}

TEST(RenderBudget, ExplicitSupersampleIsUsedAsGivenOrIsAnError) {
  Figure figure = Page(1.0, 1.0, 100.0);  // the page and bytes of the test above
  AddLine(figure, 4.0);                   // auto would choose 1
  EXPECT_EQ(PlanRender(figure, Options(4, 7)).supersample, 4);
  EXPECT_EQ(PlanRender(figure, Options(3, 6)).supersample, 3);
  try {
    PlanRender(figure, Options(4, 6));  // 6 520 000 > 6 291 456: not lowered, an error
    ADD_FAILURE() << "no error for supersample 4 over the limit";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("max_framebuffer_mib"), std::string::npos)
        << error.what();
  }
}

// 1000 × 1000 px (10 in at 100 dpi) at supersample 1: 10⁶ · 40 + 10⁶ · 8 = 48 000 000 bytes,
// between 45 MiB (47 185 920) and 46 MiB (48 234 496).
TEST(RenderBudget, AFigureThatDoesNotFitAtFactorOneIsAnError) {
  Figure figure = Page(10.0, 10.0, 100.0);
  AddLine(figure, 0.25);  // auto asks for 4 and lowers it to 1
  EXPECT_EQ(PlanRender(figure, Options(0, 46)).supersample, 1);
  EXPECT_THROW(PlanRender(figure, Options(0, 45)), InputError);
}

// 200 × 200 px (2 in at 100 dpi), supersample 1, 4× MSAA: 1 920 000 bytes in one layer,
// 3 200 000 with the layer's pair (FramebufferBytes above).
TEST(RenderBudget, StaticLayerIsKeptOnlyWhereItsExtraPairFits) {
  Figure figure = Page(2.0, 2.0, 100.0);
  AddLine(figure, 4.0);
  figure.static_layer = {figure::NewStaticLayerKey(), 1};
  EXPECT_TRUE(PlanRender(figure, Options(1, 4)).static_layer);   // 4 MiB = 4 194 304
  EXPECT_FALSE(PlanRender(figure, Options(1, 3)).static_layer);  // 3 MiB = 3 145 728
  EXPECT_EQ(PlanRender(figure, Options(1, 3)).supersample, 1);   // one layer, no error
  figure.static_layer = {};
  EXPECT_FALSE(PlanRender(figure, Options(1, 4)).static_layer);  // no key: one layer
}

// 100 × 100 px (100/144 in at 144 dpi: 2 px per pt) with a 0.5 pt line, 1 px, so auto asks
// for 2. At 4× MSAA, supersample 2: 1 720 000 bytes in one layer, 40 000 · 72 + 120 000 =
// 3 000 000 with the layer's pair; supersample 1 with the pair: 10 000 · 72 + 80 000 = 800 000.
TEST(RenderBudget, SupersampleDoesNotDependOnTheStaticLayer) {
  Figure figure = Page(100.0 / 144.0, 100.0 / 144.0, 144.0);
  ASSERT_EQ(PagePixels(figure.page).width, 100);
  AddLine(figure, 0.5);
  figure.static_layer = {figure::NewStaticLayerKey(), 1};
  // 2 MiB = 2 097 152: factor 2 fits in one layer, not with the layer (which would fit at 1).
  const RenderPlan two_mib = PlanRender(figure, Options(0, 2));
  EXPECT_EQ(two_mib.supersample, 2);
  EXPECT_FALSE(two_mib.static_layer);
  const RenderPlan three_mib = PlanRender(figure, Options(0, 3));  // 3 145 728
  EXPECT_EQ(three_mib.supersample, 2);
  EXPECT_TRUE(three_mib.static_layer);
}

TEST(RenderBudget, OptionsOutsideTheirRangesAreInputErrors) {
  const Figure figure = Page(1.0, 1.0, 72.0);
  for (int msaa : {1, 2, 4}) EXPECT_NO_THROW(PlanRender(figure, Options(0, 64, msaa)));
  for (int msaa : {0, 3, 8}) EXPECT_THROW(PlanRender(figure, Options(0, 64, msaa)), InputError);
  for (int factor = 0; factor <= kMaxSupersample; ++factor) {
    EXPECT_NO_THROW(PlanRender(figure, Options(factor, 64)));
  }
  EXPECT_THROW(PlanRender(figure, Options(-1, 64)), InputError);
  EXPECT_THROW(PlanRender(figure, Options(kMaxSupersample + 1, 64)), InputError);
  EXPECT_THROW(PlanRender(figure, Options(0, 0)), InputError);
}

TEST(RenderBudget, PagesUnderOnePixelAreInputErrors) {
  // At 64 dpi: 1/128 in = 0.5 px -> 1 px (allowed); 1/256 in = 0.25 px -> 0 px (an error).
  EXPECT_EQ(PlanRender(Page(1.0 / 128.0, 1.0, 64.0), {}).page.width, 1);
  EXPECT_THROW(PlanRender(Page(1.0 / 256.0, 1.0, 64.0), {}), InputError);
  EXPECT_THROW(PlanRender(Page(1.0, 0.0, 64.0), {}), InputError);
}

TEST(RenderBudget, DescribeNamesEachOption) {
  EXPECT_EQ(RenderOptions{}.Describe(), "msaa=4 supersample=auto max_framebuffer_mib=1024");
  EXPECT_EQ(Options(3, 64, 2).Describe(), "msaa=2 supersample=3 max_framebuffer_mib=64");
}

}  // namespace
}  // namespace gyrophase::render
