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

// B · (8 · samples · p + 4) + 4 · (occluder ? T : 1) + 4 · B / f² · (f > 1 ? 2 : 1) + 4 · P,
// with B the band's target pixels, T the target's, P the page's, p = 2 with a static layer.
TEST(RenderBudget, FramebufferBytesCountsEachBufferPerPixel) {
  // One band, P = T = B = 40000, occluder: 40000 · 36 + 160 000 + 160 000 + 160 000.
  EXPECT_EQ(FramebufferBytes({{200, 200}, 4, 1, 200, false, true}), 1'920'000u);
  // With the layer's pair: 40000 · 68 + 480 000.
  EXPECT_EQ(FramebufferBytes({{200, 200}, 4, 1, 200, true, true}), 3'200'000u);
  // No mesh: the occluder is one texel, 4 bytes instead of 160 000.
  EXPECT_EQ(FramebufferBytes({{200, 200}, 4, 1, 200, false, false}), 1'760'004u);
  // P = 5000, T = B = 45000 (f = 3): 45000 · (8·2 + 4) + 180 000 + 4 · 5000 · 2 + 20 000.
  EXPECT_EQ(FramebufferBytes({{100, 50}, 2, 3, 150, false, true}), 1'140'000u);
  // 45000 · (8·2·2 + 4) + 240 000.
  EXPECT_EQ(FramebufferBytes({{100, 50}, 2, 3, 150, true, true}), 1'860'000u);
  // Bands of 30 target rows (10 page rows): B = 9000, 9000 · 20 + 180 000 + 4 · 1000 · 2 +
  // 20 000.
  EXPECT_EQ(FramebufferBytes({{100, 50}, 2, 3, 30, false, true}), 388'000u);
  // One pixel, no MSAA, no supersampling: 1 · (8 + 4) + 4 + 4 + 4.
  EXPECT_EQ(FramebufferBytes({{1, 1}, 1, 1, 1, false, true}), 24u);
}

// The whole target while its multisampled bytes W_t · H_t · samples · 8 fit band_mib; else the
// rows that fit, rounded down to a multiple of f, at least f.
TEST(RenderBudget, BandRowsFillTheBandBudgetInWholeRowsOfPagePixels) {
  EXPECT_EQ(BandRows({200, 200}, 4, 1, 16), 200);  // 1.28 MB: one band
  // 2048 · 4 · 8 = 65 536 bytes a row: exactly 256 rows in 16 MiB, and the whole 512 rows
  // (32 MiB) in 32 MiB.
  EXPECT_EQ(BandRows({2048, 2048}, 4, 1, 16), 256);
  EXPECT_EQ(BandRows({2048, 512}, 4, 1, 32), 512);
  EXPECT_EQ(BandRows({2048, 513}, 4, 1, 32), 512);
  // f = 3: 3000 · 32 = 96 000 bytes a row, 174.76 rows -> 174 (58 page rows).
  EXPECT_EQ(BandRows({1000, 1000}, 4, 3, 16), 174);
  // f = 4: 4000 · 32 = 128 000 bytes a row, 131.07 rows -> 128 (32 page rows).
  EXPECT_EQ(BandRows({1000, 1000}, 4, 4, 16), 128);
  // 80 000 · 32 = 2 560 000 bytes a row: not one row in 1 MiB, still f rows.
  EXPECT_EQ(BandRows({20000, 10}, 4, 4, 1), 4);
  // No MSAA: 8 bytes a sample, 2048 · 8 a row: 1024 rows in 16 MiB.
  EXPECT_EQ(BandRows({2048, 4096}, 1, 1, 16), 1024);
}

// The default options' example (RenderOptions): 7 in × 600 dpi = 4200 px square at supersample
// 1, 4200 · 32 = 134 400 bytes a row, 124 rows a band (16 665 600 bytes), 34 bands; with an
// occluder 520 800 · 36 + 70 560 000 + 2 083 200 + 70 560 000 = 161 952 000 bytes (154.5 MiB).
TEST(RenderBudget, TheDefaultExampleFitsTheDefaultLimit) {
  const FramebufferLayout layout{{4200, 4200}, 4, 1, BandRows({4200, 4200}, 4, 1, 16), false, true};
  EXPECT_EQ(layout.band_rows, 124);
  EXPECT_EQ(layout.bands(), 34);
  EXPECT_EQ(FramebufferBytes(layout), 161'952'000u);
  EXPECT_LE(FramebufferBytes(layout), RenderOptions{}.max_framebuffer_mib * kMiB);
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
// One band each (at most 400² · 32 = 5.12 MB), no mesh (a 4-byte occluder). Bytes at 4× MSAA:
// supersample 4: 160 000 · 36 + 4 + 80 000 + 40 000 = 5 880 004;
// 3: 90 000 · 36 + 4 + 80 000 + 40 000 = 3 360 004; 2: 40 000 · 36 + 4 + 120 000 = 1 560 004;
// 1: 10 000 · 36 + 4 + 40 000 + 40 000 = 440 004.
TEST(RenderBudget, AutoSupersampleIsLoweredUntilTheFramebuffersFit) {
  Figure figure = Page(1.0, 1.0, 100.0);
  AddLine(figure, 0.25);
  EXPECT_EQ(PlanRender(figure, Options(0, 6)).supersample, 4);  // 6 MiB = 6 291 456
  EXPECT_EQ(PlanRender(figure, Options(0, 5)).supersample, 3);  // 5 MiB = 5 242 880
  EXPECT_EQ(PlanRender(figure, Options(0, 3)).supersample, 2);  // 3 MiB = 3 145 728
  EXPECT_EQ(PlanRender(figure, Options(0, 1)).supersample, 1);  // 1 MiB = 1 048 576
}

// A mesh makes the occluder cover the target: 4 bytes per target pixel more.
TEST(RenderBudget, AMeshCountsTheOccluderOverTheTarget) {
  Figure figure = Page(1.0, 1.0, 100.0);
  AddLine(figure, 4.0);  // supersample 1
  EXPECT_FALSE(PlanRender(figure, {}).occluder);
  figure.items.emplace_back(figure::Mesh{});
  const RenderPlan plan = PlanRender(figure, {});
  EXPECT_TRUE(plan.occluder);
  EXPECT_EQ(FramebufferBytes(plan.Layout(4)), 10'000u * 36 + 40'000 + 40'000 + 40'000);
}

// Figures larger than one band are planned in bands; a static layer keeps one band.
TEST(RenderBudget, LargeTargetsArePlannedInBandsExceptWithAStaticLayer) {
  Figure figure = Page(2048.0 / 72.0, 2048.0 / 72.0, 72.0);  // 2048 px square, 1 px per pt
  AddLine(figure, 4.0);                                      // supersample 1
  const RenderPlan plan = PlanRender(figure, {});
  EXPECT_EQ(plan.band_rows, 256);
  EXPECT_EQ(plan.Layout(4).bands(), 8);
  RenderOptions wide;
  wide.band_mib = 128;  // 2048² · 32 bytes = 128 MiB: one band
  EXPECT_EQ(PlanRender(figure, wide).band_rows, 2048);
  figure.static_layer = {figure::NewStaticLayerKey(), 1};
  const RenderPlan layered = PlanRender(figure, {});
  ASSERT_TRUE(layered.static_layer);
  EXPECT_EQ(layered.band_rows, 2048);
}

TEST(RenderBudget, ExplicitSupersampleIsUsedAsGivenOrIsAnError) {
  Figure figure = Page(1.0, 1.0, 100.0);  // the page and bytes of the test above
  AddLine(figure, 4.0);                   // auto would choose 1
  EXPECT_EQ(PlanRender(figure, Options(4, 6)).supersample, 4);
  EXPECT_EQ(PlanRender(figure, Options(3, 4)).supersample, 3);
  try {
    PlanRender(figure, Options(4, 5));  // 5 880 004 > 5 242 880: not lowered, an error
    ADD_FAILURE() << "no error for supersample 4 over the limit";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("max_framebuffer_mib"), std::string::npos)
        << error.what();
  }
}

// 1000 × 1000 px (10 in at 100 dpi), in bands of 16 MiB, no mesh. Supersample 1: 524 rows
// (32 000 bytes a row), 524 000 · 36 + 4 + 2 096 000 + 4 000 000 = 24 960 004 bytes;
// 2: 262 rows of 64 000 bytes, 524 000 · 36 + 4 + 1 048 000 + 4 000 000 = 23 912 004;
// 3: 174 rows of 96 000, 522 000 · 36 + 4 + 464 000 + 4 000 000 = 23 256 004;
// 4: 128 rows of 128 000, 512 000 · 36 + 4 + 256 000 + 4 000 000 = 22 688 004.
// In bands the factor hardly changes the bytes: the band's samples stay within 16 MiB.
TEST(RenderBudget, AFigureThatFitsAtNoFactorIsAnError) {
  Figure figure = Page(10.0, 10.0, 100.0);
  AddLine(figure, 0.25);                                       // auto asks for 4
  const RenderPlan plan = PlanRender(figure, Options(0, 22));  // 22 MiB = 23 068 672
  EXPECT_EQ(plan.supersample, 4);
  EXPECT_EQ(plan.band_rows, 128);
  EXPECT_THROW(PlanRender(figure, Options(0, 21)), InputError);  // 22 020 096: none fits
  EXPECT_EQ(PlanRender(figure, Options(1, 24)).band_rows, 524);  // 25 165 824
  EXPECT_THROW(PlanRender(figure, Options(1, 23)), InputError);  // 24 117 248
}

// 200 × 200 px (2 in at 100 dpi), supersample 1, 4× MSAA, no mesh: 1 760 004 bytes in one
// layer, 40 000 · 68 + 4 + 320 000 = 3 040 004 with the layer's pair.
TEST(RenderBudget, StaticLayerIsKeptOnlyWhereItsExtraPairFits) {
  Figure figure = Page(2.0, 2.0, 100.0);
  AddLine(figure, 4.0);
  figure.static_layer = {figure::NewStaticLayerKey(), 1};
  EXPECT_TRUE(PlanRender(figure, Options(1, 3)).static_layer);   // 3 MiB = 3 145 728
  EXPECT_FALSE(PlanRender(figure, Options(1, 2)).static_layer);  // 2 MiB = 2 097 152
  EXPECT_EQ(PlanRender(figure, Options(1, 2)).supersample, 1);   // one layer, no error
  figure.static_layer = {};
  EXPECT_FALSE(PlanRender(figure, Options(1, 3)).static_layer);  // no key: one layer
}

// 100 × 100 px (100/144 in at 144 dpi: 2 px per pt) with a 0.5 pt line, 1 px, so auto asks
// for 2. At 4× MSAA, no mesh, supersample 2: 1 560 004 bytes in one layer, 40 000 · 68 + 4 +
// 120 000 = 2 840 004 with the layer's pair; supersample 1 with the pair: 10 000 · 68 + 4 +
// 80 000 = 760 004.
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
  RenderOptions no_bands = Options(0, 64);
  no_bands.band_mib = 0;
  EXPECT_THROW(PlanRender(figure, no_bands), InputError);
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
  EXPECT_EQ(RenderOptions{}.Describe(),
            "msaa=4 supersample=auto max_framebuffer_mib=1024 band_mib=16");
  EXPECT_EQ(Options(3, 64, 2).Describe(),
            "msaa=2 supersample=3 max_framebuffer_mib=64 band_mib=16");
}

}  // namespace
}  // namespace gyrophase::render
