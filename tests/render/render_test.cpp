// Render tests on figures whose pixels are known by construction: the projection of a view is
// checked against hand-derived cameras, the sphere's silhouette against its analytic circle.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "figure/demo_figure.h"
#include "figure/view.h"
#include "io/png.h"
#include "model/error.h"
#include "render/renderer.h"
#include "render/target_geometry.h"

namespace gyrophase::render {
namespace {

using figure::Figure;
using figure::Image;
using figure::Point;

Renderer& RendererFor(Backend backend) {
  static std::unique_ptr<RenderContext> osmesa, egl;
  static std::unique_ptr<Renderer> osmesa_renderer, egl_renderer;
  auto& context = backend == Backend::kEgl ? egl : osmesa;
  auto& renderer = backend == Backend::kEgl ? egl_renderer : osmesa_renderer;
  if (!renderer) {
    context = MakeContext(backend);
    renderer = std::make_unique<Renderer>(*context);
  }
  return *renderer;
}

// A page of `size_px` square at 72 dpi (1 pt = 1 px) with one view filling it.
Figure SquarePage(int size_px, double azimuth_deg, double elevation_deg, double half_extent) {
  Figure figure;
  figure.page = {size_px / 72.0, size_px / 72.0, 72.0, figure::kWhite};
  figure.views.push_back({figure::Camera{azimuth_deg, elevation_deg, Point::Zero(), half_extent},
                          figure::Rect{0.0, 0.0, double(size_px), double(size_px)}});
  return figure;
}

// Coverage in [0, 1] of a pixel by `ink` drawn over white, from its red channel.
double Coverage(const Image& image, int x, int y, double ink_red) {
  return (255.0 - image.Pixel(x, y)[0]) / (255.0 - ink_red);
}

struct Moments {
  double mass = 0.0;  // pixels
  double x = 0.0;     // centroid, pixel-index coordinates (column, row from the top)
  double y = 0.0;
};

Moments InkMoments(const Image& image, double ink_red) {
  Moments m;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double c = Coverage(image, x, y, ink_red);
      m.mass += c;
      m.x += c * x;
      m.y += c * y;
    }
  }
  m.x /= m.mass;
  m.y /= m.mass;
  return m;
}

// A page point (pt, y up) in pixel-index coordinates at 72 dpi: pixel (i, j) covers
// [i, i+1] × [H-j-1, H-j], so its centre is at (i + 0.5, H - j - 0.5).
std::pair<double, double> PixelIndex(double x_pt, double y_pt, int height) {
  return {x_pt - 0.5, height - y_pt - 0.5};
}

const figure::Rgba kInk = figure::Rgb8(40, 40, 40);
const figure::Shading kFlat{1.0, 0.0, Eigen::Vector3d::UnitZ()};

TEST(Render, SphereSilhouetteHasTheProjectedRadiusAndCentre) {
  // 400 px page, half extent 1.25 -> 160 px per world unit; sphere r = 0.9 at (0.2, 0, 0).
  Figure figure = SquarePage(400, 30.0, 20.0, 1.25);
  figure::Sphere sphere;
  sphere.center = Point(0.2, 0.0, 0.0);
  sphere.radius = 0.9;
  sphere.fill = kInk;
  sphere.shading = kFlat;
  figure.items.emplace_back(sphere);
  const Image image = RendererFor(Backend::kOsmesa).Render(figure);
  const Moments m = InkMoments(image, 40.0);
  // Centre: (0.2, 0, 0) projects to right = 0.2·(−sin 30°) = −0.1, up = −0.2·sin 20°·cos 30°.
  const double s = 160.0;
  const auto [cx, cy] = PixelIndex(200.0 + s * (-0.1),
                                   200.0 + s * (-0.2 * std::sin(20.0 * std::numbers::pi / 180) *
                                                std::cos(30.0 * std::numbers::pi / 180)),
                                   400);
  // Tolerances: coverage-weighted area is exact up to the 8-bit quantisation of edge pixels
  // (±0.5/255 per pixel over ~1000 edge pixels) and the 0.05 px chord error of the
  // tessellation; 0.1 px in radius and 0.05 px in centre are well above both.
  constexpr double kRadiusTolerancePx = 0.1;
  constexpr double kCentreTolerancePx = 0.05;
  EXPECT_NEAR(std::sqrt(m.mass / std::numbers::pi), 0.9 * s, kRadiusTolerancePx);
  EXPECT_NEAR(m.x, cx, kCentreTolerancePx);
  EXPECT_NEAR(m.y, cy, kCentreTolerancePx);
}

TEST(Render, UniformShadingIsShadingWhoseColourDoesNotDependOnTheNormal) {
  EXPECT_TRUE(UniformShading({1.0, 0.0, Eigen::Vector3d::UnitZ()}));
  EXPECT_TRUE(UniformShading({0.4, 0.0, Eigen::Vector3d::UnitZ()}));  // no diffuse term
  EXPECT_TRUE(UniformShading({1.2, 0.3, Eigen::Vector3d::UnitZ()}));  // saturated at 1
  EXPECT_FALSE(UniformShading({0.72, 0.3, Eigen::Vector3d::UnitZ()}));
  EXPECT_FALSE(UniformShading({1.0, -0.3, Eigen::Vector3d::UnitZ()}));  // darkens toward the light
}

// A sphere of one colour that no later mesh or sphere depth-tests is drawn as its silhouette
// ring's polygon alone (target_geometry.h SphereSurface::kSilhouette). Oracle: the same figure with
// a later mesh of zero area (it draws nothing, but makes the sphere's depth matter, so the
// sphere is drawn as the stacked hemisphere). Both fill the same polygon, so every sample must
// get the same coverage: the pixels must be identical, not merely close. Checked off-centre
// (edge samples at every sub-pixel phase), with its outline, in one band and in many (its
// large triangles then reach far outside most bands), and at supersampling 2.
TEST(Render, FlatSphereAsItsSilhouettePolygonGivesThePixelsOfTheHemisphere) {
  Renderer& renderer = RendererFor(Backend::kOsmesa);
  const Figure page = SquarePage(301, 30.0, 20.0, 1.25);
  figure::Sphere sphere;
  sphere.center = Point(0.17, -0.05, 0.11);
  sphere.radius = 0.93;
  sphere.fill = kInk;
  sphere.shading = kFlat;
  figure::Mesh nothing;
  nothing.view = 0;
  nothing.positions.assign(3, sphere.center);
  nothing.normals.assign(3, Point::UnitZ());
  nothing.triangles = {{0, 1, 2}};
  for (const bool outline : {false, true}) {
    if (outline) sphere.outline = figure::Stroke{figure::Rgb8(120, 30, 30), 1.3, {}, 0.0};
    Figure polygon = page;
    polygon.items.emplace_back(sphere);
    Figure hemisphere = polygon;
    hemisphere.items.emplace_back(nothing);
    for (const std::size_t band_mib : {std::size_t{1024}, std::size_t{1}}) {
      for (const int supersample : {1, 2}) {
        RenderOptions options;
        options.band_mib = band_mib;
        options.supersample = supersample;
        EXPECT_TRUE(renderer.Render(polygon, options) == renderer.Render(hemisphere, options))
            << "outline " << outline << ", band_mib " << band_mib << ", supersample "
            << supersample;
      }
    }
  }
}

TEST(Render, EachMarkerIsDrawnAtItsProjectedPosition) {
  // Camera az = 0, el = 0: toward the viewer is +x, right is +y, up is +z, so world (x, y, z)
  // lands at page (200 + s·y, 200 + s·z) with s = 100 px per unit.
  const Point points[] = {{0.0, 0.5, 0.0}, {0.3, -0.8, 0.4}, {-1.0, 0.25, -0.9}, {0.0, 0.0, 0.0}};
  for (const Point& p : points) {
    Figure figure = SquarePage(400, 0.0, 0.0, 2.0);
    figure::MarkerSet markers;
    markers.positions = {p};
    markers.view = 0;
    markers.style = {figure::MarkerShape::kCircle, 12.0, kInk, kInk, 0.0};
    figure.items.emplace_back(markers);
    const Moments m = InkMoments(RendererFor(Backend::kOsmesa).Render(figure), 40.0);
    const auto [ex, ey] = PixelIndex(200.0 + 100.0 * p.y(), 200.0 + 100.0 * p.z(), 400);
    // A symmetric disc's centroid is its centre up to 8-bit edge quantisation: 0.05 px.
    EXPECT_NEAR(m.x, ex, 0.05) << p.transpose();
    EXPECT_NEAR(m.y, ey, 0.05) << p.transpose();
    EXPECT_NEAR(m.mass, std::numbers::pi * 36.0, 1.0);  // disc of radius 6 px
  }
}

TEST(Render, ViewProjectionMatchesTheCameraFormula) {
  // A general camera: e, r, u from the formulas in figure.h, written out independently.
  const double az = 0.7, el = -0.4;
  const Eigen::Vector3d e(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Eigen::Vector3d r(-std::sin(az), std::cos(az), 0.0);
  const Eigen::Vector3d u = e.cross(r);
  Figure figure =
      SquarePage(300, az * 180.0 / std::numbers::pi, el * 180.0 / std::numbers::pi, 1.5);
  const Point p(0.4, -0.7, 0.6);
  const figure::PagePoint q = figure::Project(figure.views[0], p);
  EXPECT_NEAR(q.x_pt, 150.0 + 100.0 * p.dot(r), 1e-12);
  EXPECT_NEAR(q.y_pt, 150.0 + 100.0 * p.dot(u), 1e-12);
  EXPECT_NEAR(q.depth, p.dot(e), 1e-12);
}

TEST(Render, CurveAroundTheSphereShowsOnTheNearAndFarSide) {
  // The equator seen from elevation 20°: its near half passes below the centre (at
  // up = −sin 20°), its far half above (up = +sin 20°), inside the disc.
  Figure figure = SquarePage(400, 30.0, 20.0, 1.25);
  figure::Sphere sphere;
  sphere.fill = figure::Rgb8(200, 200, 200);
  sphere.shading = kFlat;
  figure.items.emplace_back(sphere);
  figure::Polyline equator;
  equator.points = figure::CircleOnUnitSphere(Eigen::Vector3d::UnitZ(), std::numbers::pi / 2, 720);
  equator.view = 0;
  equator.closed = true;
  equator.stroke = {figure::Rgb8(220, 0, 0), 3.0, {}, 0.0};
  equator.behind = figure::Stroke{figure::Rgb8(0, 0, 220), 3.0, {}, 0.0};
  figure.items.emplace_back(equator);
  const Image image = RendererFor(Backend::kOsmesa).Render(figure);
  const double s = 160.0, lift = s * std::sin(20.0 * std::numbers::pi / 180.0);
  const auto [nx, ny] = PixelIndex(200.0, 200.0 - lift, 400);
  const auto [fx, fy] = PixelIndex(200.0, 200.0 + lift, 400);
  const std::uint8_t* near_pixel = image.Pixel(int(std::lround(nx)), int(std::lround(ny)));
  const std::uint8_t* far_pixel = image.Pixel(int(std::lround(fx)), int(std::lround(fy)));
  EXPECT_GT(near_pixel[0], 200);
  EXPECT_LT(near_pixel[2], 30);
  EXPECT_GT(far_pixel[2], 200);
  EXPECT_LT(far_pixel[0], 30);
  // Without a behind style the far half is not drawn: the sphere's grey shows there.
  std::get<figure::Polyline>(figure.items[1]).behind.reset();
  const Image hidden = RendererFor(Backend::kOsmesa).Render(figure);
  const std::uint8_t* grey = hidden.Pixel(int(std::lround(fx)), int(std::lround(fy)));
  EXPECT_EQ(grey[0], 200);
  EXPECT_EQ(grey[2], 200);
}

TEST(Render, BackgroundIsThePageColour) {
  Figure figure = figure::DemoFigure(1.0, 0.8, 100.0);
  figure.page.background = figure::Rgb8(250, 240, 230);
  const Image image = RendererFor(Backend::kOsmesa).Render(figure);
  ASSERT_EQ(image.width, 100);
  ASSERT_EQ(image.height, 80);
  for (auto [x, y] : {std::pair{0, 0}, {99, 0}, {0, 79}, {99, 79}}) {
    const std::uint8_t* p = image.Pixel(x, y);
    EXPECT_EQ(p[0], 250);
    EXPECT_EQ(p[1], 240);
    EXPECT_EQ(p[2], 230);
    EXPECT_EQ(p[3], 255);
  }
}

TEST(Render, TextIsPresentWhereItIsAnchoredAndNowhereElse) {
  Figure figure = SquarePage(300, 0.0, 0.0, 1.0);
  figure::Text text;
  text.utf8 = "Legend Ω₁";
  text.anchor = Point(40.0, 250.0, 0.0);
  text.size_pt = 14.0;
  text.color = kInk;
  figure.items.emplace_back(text);
  Renderer& renderer = RendererFor(Backend::kOsmesa);
  const Image image = renderer.Render(figure);
  const figure::GlyphRun run = renderer.fonts().Layout(figure::Font::kSans, text.utf8);
  // Ink must lie inside the text's box (advance × ascender..descender), with 2 px for
  // anti-aliasing and side bearings, and fill a fair share of it.
  const double x0 = 40.0 - 2.0, x1 = 40.0 + run.advance_em * 14.0 + 2.0;
  const double top = 300.0 - (250.0 + run.metrics.ascender * 14.0) - 2.0;
  const double bottom = 300.0 - (250.0 + run.metrics.descender * 14.0) + 2.0;
  double inside = 0.0, outside = 0.0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double c = Coverage(image, x, y, 40.0);
      (x >= x0 && x <= x1 && y >= top && y <= bottom ? inside : outside) += c;
    }
  }
  EXPECT_EQ(outside, 0.0);
  EXPECT_GT(inside, 0.1 * (x1 - x0) * (bottom - top));
}

// A frame of a synthetic animation: the demo figure (sphere, curves, markers, text) as the
// static layer, then a translucent curve (it uses the stencil) and a marker that move with
// `t`. No text after the layer, so the layered figure must draw exactly the pixels of the
// same figure without a layer (the layer's glyph atlas is then the whole figure's).
Figure LayeredFrame(double t, std::uint64_t key) {
  Figure figure = figure::DemoFigure(2.0, 2.0, 100.0);
  figure.static_layer = {key, figure.items.size()};
  figure::Polyline curve;
  for (int k = 0; k <= 60; ++k) {
    const double a = t + 0.05 * k;
    curve.points.push_back(Point(std::cos(a), std::sin(a), 0.3).normalized());
  }
  curve.view = 0;
  curve.stroke = {figure::WithAlpha(figure::Rgb8(200, 30, 30), 0.6), 2.5, {}, 0.0};
  curve.behind = figure::Stroke{figure::WithAlpha(figure::Rgb8(200, 30, 30), 0.2), 2.5, {}, 0.0};
  figure.items.emplace_back(curve);
  figure::MarkerSet marker;
  marker.positions = {curve.points.back()};
  marker.view = 0;
  marker.style = {figure::MarkerShape::kCircle, 6.0, figure::Rgb8(200, 30, 30), kInk, 0.6};
  figure.items.emplace_back(marker);
  return figure;
}

// The renderer keeps a static layer's samples and copies them into the next frame with the
// same key instead of drawing them: the frames have exactly the pixels of the same figures
// drawn from scratch (no layer, in one band like a layered figure: bands move vertices by
// rounding, BandsGiveThePixelsOfOneBandWithinRounding), the layer is reused from the second
// frame on, and a render of anything else in between (or another key, or another item count)
// draws it anew.
TEST(Render, StaticLayerIsReusedWithExactlyThePixelsOfAFullDraw) {
  Renderer& renderer = RendererFor(Backend::kOsmesa);
  const std::uint64_t key = figure::NewStaticLayerKey();
  std::vector<Image> frames;
  std::vector<bool> reused;
  for (int k = 0; k < 3; ++k) {
    RenderTimings timings;
    frames.push_back(renderer.Render(LayeredFrame(0.7 * k, key), {}, &timings));
    reused.push_back(timings.static_layer_reused);
  }
  EXPECT_EQ(reused, (std::vector<bool>{false, true, true}));
  RenderOptions one_band;
  one_band.band_mib = 1024;
  for (int k = 0; k < 3; ++k) {
    Figure plain = LayeredFrame(0.7 * k, key);
    plain.static_layer = {};
    RenderTimings timings;
    EXPECT_TRUE(renderer.Render(plain, one_band, &timings) == frames[static_cast<std::size_t>(k)])
        << "frame " << k;
    EXPECT_FALSE(timings.static_layer_reused);
  }
  // After the plain renders the kept layer is gone; another key or item count never reuses it.
  RenderTimings timings;
  EXPECT_TRUE(renderer.Render(LayeredFrame(1.4, key), {}, &timings) == frames[2]);
  EXPECT_FALSE(timings.static_layer_reused);
  Figure other_key = LayeredFrame(1.4, figure::NewStaticLayerKey());
  EXPECT_TRUE(renderer.Render(other_key, {}, &timings) == frames[2]);
  EXPECT_FALSE(timings.static_layer_reused);
  Figure fewer = LayeredFrame(1.4, other_key.static_layer.key);
  fewer.static_layer.items -= 1;
  EXPECT_TRUE(renderer.Render(fewer, {}, &timings) == frames[2]);
  EXPECT_FALSE(timings.static_layer_reused);
}

// Where the kept samples would not fit max_framebuffer_mib, the figure is drawn in one layer
// (nothing kept, nothing reused) instead of failing: 200 × 200 px at 4× MSAA needs about
// 1.9 MB of framebuffers, 3.2 MB with the layer's pair (FramebufferBytes), and the limit is
// 2 MiB.
TEST(Render, StaticLayerThatDoesNotFitTheMemoryLimitIsDrawnInOneLayer) {
  Renderer& renderer = RendererFor(Backend::kOsmesa);
  RenderOptions options;
  options.supersample = 1;
  options.max_framebuffer_mib = 2;
  const bool meshes = PlanRender(LayeredFrame(0.0, 1), options).occluder;
  ASSERT_LE(FramebufferBytes({{200, 200}, 4, 1, 200, false, meshes}), 2u << 20);
  ASSERT_GT(FramebufferBytes({{200, 200}, 4, 1, 200, true, meshes}), 2u << 20);
  const std::uint64_t key = figure::NewStaticLayerKey();
  RenderTimings timings;
  renderer.Render(LayeredFrame(0.0, key), options, &timings);
  const Image second = renderer.Render(LayeredFrame(0.7, key), options, &timings);
  EXPECT_FALSE(timings.static_layer_reused);
  Figure plain = LayeredFrame(0.7, key);
  plain.static_layer = {};
  EXPECT_TRUE(renderer.Render(plain, options) == second);
}

// Largest difference of any channel between two images of one size, and how many pixels differ.
struct ImageDifference {
  int largest = 0;
  std::size_t pixels = 0;
};
ImageDifference Difference(const Image& a, const Image& b) {
  ImageDifference d;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    int pixel = 0;
    for (std::size_t c = 0; c < 4; ++c)
      pixel = std::max(pixel, std::abs(a.rgba[i + c] - b.rgba[i + c]));
    d.largest = std::max(d.largest, pixel);
    d.pixels += pixel > 0 ? 1 : 0;
  }
  return d;
}

// A target drawn in bands (render_budget.h) has the pixels of the same target in one band,
// within rounding: each band draws the same vertices through a viewport moved by the band, and
// only a position's rounding to the rasteriser's 1/256 px grid can differ. A vertex that rounds
// differently moves an edge by one grid step, so a sample near the edge may change sides: its
// pixel changes by at most that sample's weight, 1/(msaa · f²), of the largest contrast (255
// levels): kOneSampleLevels. Anti-aliased strokes, whose coverage falls to 0 at their fringe,
// change far less (1 level here). Such vertices are few, so few pixels change:
// kRoundingShare, 0.1 % (0.02 % measured at both factors). A seam at a band's edge would
// change a whole row. The bands here are 1 MiB: many bands, a last band shorter than the
// others (the target's rows are no multiple of the band's), with supersampling (the band's
// rows a multiple of the factor) and without.
TEST(Render, BandsGiveThePixelsOfOneBandWithinRounding) {
  constexpr double kRoundingShare = 0.001;
  Renderer& renderer = RendererFor(Backend::kOsmesa);
  Figure figure = figure::DemoFigure(2.0, 1.7, 150.0);  // 300 × 255 px
  // A thick line across the page, clipped to a box over several bands: the clip moves with
  // each band.
  figure::Polyline clipped;
  clipped.points = {Point(10.0, 10.0, 0.0), Point(134.0, 112.0, 0.0)};
  clipped.stroke = {kInk, 6.0, {}, 0.0};
  clipped.clip = figure::Rect{30.0, 25.0, 80.0, 60.0};
  figure.items.emplace_back(clipped);
  // An opaque plane through the view (a mesh: the occluder depth) and a line through it, drawn
  // in front and behind in two styles: the occluder is looked up in every band.
  figure::Mesh plane;
  plane.positions = {Point(-2.0, -2.0, 0.0), Point(2.0, -2.0, 0.0), Point(2.0, 2.0, 0.0),
                     Point(-2.0, 2.0, 0.0)};
  plane.normals.assign(4, Point(0.0, 0.0, 1.0));
  plane.triangles = {{0, 1, 2}, {0, 2, 3}};
  plane.fill = figure::Rgb8(200, 210, 230);
  figure.items.emplace_back(plane);
  figure::Polyline through;
  for (int k = 0; k <= 40; ++k) {
    const double s = -1.5 + 3.0 * k / 40.0;
    through.points.push_back(Point(s, 0.3 * s, 0.8 * s));
  }
  through.view = 0;
  through.stroke = {kInk, 2.0, {}, 0.0};
  through.behind = figure::Stroke{figure::Rgb8(200, 30, 30), 2.0, {3.0, 2.0}, 0.0};
  figure.items.emplace_back(through);
  for (int supersample : {1, 3}) {
    RenderOptions bands, one;
    bands.supersample = one.supersample = supersample;
    bands.band_mib = 1;
    one.band_mib = 1024;
    const int kOneSampleLevels =
        static_cast<int>(std::ceil(255.0 / (bands.msaa_samples * supersample * supersample)));
    const RenderPlan plan = PlanRender(figure, bands);
    ASSERT_TRUE(plan.occluder);
    ASSERT_GT(plan.Layout(bands.msaa_samples).bands(), 2) << supersample;
    ASSERT_NE(plan.page.height * supersample % plan.band_rows, 0) << supersample;
    ASSERT_EQ(PlanRender(figure, one).Layout(one.msaa_samples).bands(), 1);
    const Image banded = renderer.Render(figure, bands);
    const Image whole = renderer.Render(figure, one);
    ASSERT_EQ(banded.width, whole.width);
    ASSERT_EQ(banded.height, whole.height);
    const ImageDifference d = Difference(banded, whole);
    EXPECT_LE(d.largest, kOneSampleLevels) << supersample;
    EXPECT_LE(static_cast<double>(d.pixels),
              kRoundingShare * static_cast<double>(whole.width * whole.height))
        << supersample;
    EXPECT_TRUE(renderer.Render(figure, bands) == banded) << supersample;  // deterministic
  }
}

TEST(Render, StaticLayerPromisesAreChecked) {
  Figure too_many = LayeredFrame(0.0, figure::NewStaticLayerKey());
  too_many.static_layer.items = too_many.items.size() + 1;
  EXPECT_THROW(figure::ValidateFigure(too_many), InputError);
  Figure sphere_after = LayeredFrame(0.0, figure::NewStaticLayerKey());
  sphere_after.items.emplace_back(figure::Sphere{});
  EXPECT_THROW(figure::ValidateFigure(sphere_after), InputError);
}

TEST(Render, OsmesaAndEglGiveIdenticalPixels) {
  const Figure figure = figure::DemoFigure(2.0, 2.0, 150.0);
  const Image osmesa = RendererFor(Backend::kOsmesa).Render(figure);
  const Image egl = RendererFor(Backend::kEgl).Render(figure);
  EXPECT_TRUE(osmesa == egl);
}

TEST(Render, TwoRunsGiveIdenticalPixels) {
  const Figure figure = figure::DemoFigure(2.0, 2.0, 150.0);
  Renderer& renderer = RendererFor(Backend::kOsmesa);
  const Image first = renderer.Render(figure);
  renderer.Render(figure::DemoFigure(1.0, 1.0, 100.0));  // another size in between
  EXPECT_TRUE(first == renderer.Render(figure));
}

// RenderRows hands over Render's pixels: every row once, top first, the same bytes. Oracle:
// Render's image. Checked in one band and in many (the last band shorter than the others),
// supersampled, and for a figure with a static layer (one band, the page at once).
TEST(Render, RowsAreTheImagesRowsTopFirst) {
  Renderer& renderer = RendererFor(Backend::kOsmesa);
  const Figure demo = figure::DemoFigure(2.0, 1.7, 150.0);  // 300 × 255 px
  const Figure layered = LayeredFrame(0.3, figure::NewStaticLayerKey());
  struct Case {
    const Figure* figure;
    std::size_t band_mib;
    int supersample;
  };
  for (const Case& c :
       {Case{&demo, 1024, 1}, Case{&demo, 1, 1}, Case{&demo, 1, 3}, Case{&layered, 1024, 1}}) {
    RenderOptions options;
    options.band_mib = c.band_mib;
    options.supersample = c.supersample;
    const Image whole = renderer.Render(*c.figure, options);
    Image rows;
    rows.width = whole.width;
    rows.height = whole.height;
    int next = 0;
    bool in_order = true;
    renderer.RenderRows(*c.figure, options, [&](int y, const std::uint8_t* rgba) {
      in_order = in_order && y == next++;
      rows.rgba.insert(rows.rgba.end(), rgba, rgba + 4 * static_cast<std::size_t>(whole.width));
    });
    EXPECT_TRUE(in_order) << c.band_mib << " " << c.supersample;
    EXPECT_EQ(next, whole.height);
    EXPECT_TRUE(rows == whole) << c.band_mib << " " << c.supersample;
  }
}

TEST(Render, PngDecodesToTheRenderedPixels) {
  const Figure figure = figure::DemoFigure(2.0, 1.5, 150.0);
  const RenderOptions options;
  const Image image = RendererFor(Backend::kOsmesa).Render(figure, options);
  const std::string path = (std::filesystem::path(testing::TempDir()) / "demo.png").string();
  const std::vector<io::PngText> text = {{"Software", "gyrophase"},
                                         {"gyrophase render", options.Describe()}};
  io::WritePng(path, image, text);
  const io::DecodedPng decoded = io::ReadPng(path);
  EXPECT_TRUE(decoded.image == image);
  EXPECT_EQ(decoded.text, text);
}

TEST(Render, TranslucentImageRoundTripsThroughPng) {
  Figure figure = SquarePage(64, 0.0, 0.0, 1.0);
  figure.page.background = figure::Rgba{1.0, 1.0, 1.0, 0.0};
  figure::MarkerSet markers;
  markers.positions = {Point(32.0, 32.0, 0.0)};
  markers.style = {figure::MarkerShape::kDiamond, 30.0, figure::Rgb8(0, 114, 178, 0.5), kInk, 1.0};
  figure.items.emplace_back(markers);
  const Image image = RendererFor(Backend::kOsmesa).Render(figure);
  EXPECT_EQ(image.Pixel(0, 0)[3], 0);
  EXPECT_GT(image.Pixel(32, 32)[3], 100);
  EXPECT_LT(image.Pixel(32, 32)[3], 160);
  EXPECT_TRUE(io::DecodePng(io::EncodePng(image, {}), "memory").image == image);
}

TEST(Render, AutoSupersamplingRaisesThinStrokesToTwoPixels) {
  Figure figure = SquarePage(100, 0.0, 0.0, 1.0);
  figure::Polyline line;
  line.points = {Point(10, 10, 0), Point(90, 90, 0)};
  line.stroke.width_pt = 0.5;  // 0.5 px at 72 dpi -> factor 4
  figure.items.emplace_back(line);
  RenderTimings timings;
  RendererFor(Backend::kOsmesa).Render(figure, {}, &timings);
  EXPECT_EQ(timings.supersample, 4);
  std::get<figure::Polyline>(figure.items[0]).stroke.width_pt = 2.0;
  RendererFor(Backend::kOsmesa).Render(figure, {}, &timings);
  EXPECT_EQ(timings.supersample, 1);
}

TEST(Render, BadSizesAndOptionsAreClearErrors) {
  Renderer& renderer = RendererFor(Backend::kOsmesa);
  Figure zero = figure::DemoFigure(1.0, 1.0, 100.0);
  zero.page.width_in = 0.0;
  EXPECT_THROW(renderer.Render(zero), InputError);
  Figure tiny = figure::DemoFigure(0.001, 1.0, 100.0);
  EXPECT_THROW(renderer.Render(tiny), InputError);
  // 20 in × 1200 dpi = 24000 px square: far above the default 1024 MiB.
  const Figure huge = figure::DemoFigure(20.0, 20.0, 1200.0);
  try {
    renderer.Render(huge);
    ADD_FAILURE() << "no error for a 24000 px figure";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("max_framebuffer_mib"), std::string::npos)
        << error.what();
  }
  RenderOptions options;
  options.msaa_samples = 3;
  EXPECT_THROW(renderer.Render(figure::DemoFigure(1.0, 1.0, 100.0), options), InputError);
  options = {};
  options.max_framebuffer_mib = 1;  // a 100 px figure needs ~0.5 MiB at supersample 1
  options.supersample = 4;
  EXPECT_THROW(renderer.Render(figure::DemoFigure(1.0, 1.0, 100.0), options), InputError);
  EXPECT_THROW(ParseBackend("vulkan"), InputError);
}

}  // namespace
}  // namespace gyrophase::render
