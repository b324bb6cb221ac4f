// The spin-up figure's layout (issue 12 §4) over every shipped scene (assets/scenes) × {linear,
// log Ω} × page sizes, checked with the layout audit (figure/layout_audit.h): nothing off the
// page, no text over text, no label crossed by a curve, and every visible band named; the
// symmetric-log torque axis shows the sign change of the smallest lobe; and, independently of
// the audit, on rendered pixels: the outer ring of pixels is background.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "figure/layout_audit.h"
#include "figure_render_test_util.h"
#include "io/scene_file.h"
#include "model/error.h"
#include "pipeline/figure_request.h"
#include "pipeline/scene_figures.h"
#include "pipeline/scene_suspension.h"
#include "plot/spinup_figure.h"

namespace gyrophase::plot {
namespace {
namespace fs = std::filesystem;

struct PageSize {
  const char* name;
  double width_in, height_in;
};
constexpr PageSize kPages[] = {{"3.5x2.6in", 3.5, 2.6}, {"2.5x2in", 2.5, 2.0}, {"7x5in", 7.0, 5.0}};

using testing::ShippedScenes;

const SpinUpAnalysis& AnalysisOf(const fs::path& path) {
  static std::map<fs::path, SpinUpAnalysis> cache;
  auto it = cache.find(path);
  if (it == cache.end()) {
    const Scene scene = LoadScene(path.string());
    it =
        cache
            .emplace(path, AnalyzeSpinUp(MakeSuspension(scene), {scene.spin.rho, scene.spin.sigma}))
            .first;
  }
  return it->second;
}

SpinUpFigureOptions OptionsFor(const PageSize& page, bool log_omega, double dpi) {
  SpinUpFigureOptions o;
  o.width_in = page.width_in;
  o.height_in = page.height_in;
  o.dpi = dpi;
  o.log_omega = log_omega;
  o.samples = 600;  // half the default: the same layout decisions, half the audit's segments
  return o;
}

// Bands with a visible part in the figure's Ω range.
int VisibleBands(const SpinUpAnalysis& a, const OmegaRange& range) {
  int n = 0;
  for (const SpeedBand& b : a.bands)
    n += b.effect != TorqueEffect::kNone && std::min(b.to, range.max) > std::max(b.from, range.min);
  return n;
}

TEST(SpinUpLayout, EverySceneAndPageLabelsClearOfTheCurveAndEachOther) {
  const figure::FontSet fonts;
  int figures = 0;
  for (const fs::path& scene : ShippedScenes()) {
    const SpinUpAnalysis& analysis = AnalysisOf(scene);
    if (analysis.torque_vanishes) continue;  // no curve (free_body.toml: a passive suspension)
    for (const PageSize& page : kPages) {
      for (const bool log_omega : {false, true}) {
        const SpinUpFigureOptions o = OptionsFor(page, log_omega, 100.0);
        const figure::Figure f = SpinUpFigure(analysis, o);
        const figure::LayoutAudit audit = figure::AuditLayout(f, fonts);
        const std::string where =
            scene.filename().string() + " " + page.name + (log_omega ? " log" : " linear");
        EXPECT_EQ(audit.outside_page, 0) << where;
        EXPECT_EQ(audit.text_overlaps, 0) << where;
        EXPECT_EQ(audit.label_curve_overlaps, 0) << where;
        int names = 0;
        for (const figure::AuditEntry& e : audit.entries)
          names +=
              e.kind == figure::AuditKind::kText && (e.label == "spin-up" || e.label == "braking");
        EXPECT_EQ(names, VisibleBands(analysis, SpinUpOmegaRange(analysis, o))) << where;
        ++figures;
      }
    }
  }
  EXPECT_GE(figures, 7 * 3 * 2);  // the shipped scenes with a spin torque
}

// astatic_regulator.toml: Im N1 reaches ~1e3 N/m in the braking band but only ~1e-3 N/m below
// the stable speed 1.034 rad/s. The default scale is symlog, and on it the curve below 1.034
// rad/s rises clear of the zero line; on a linear axis (forced) it does not, which is what the
// scale is for.
TEST(SpinUpLayout, SymLogShowsTheSmallLobeOfTheAstaticRegulator) {
  const SpinUpAnalysis& analysis =
      AnalysisOf(fs::path(GYROPHASE_SOURCE_DIR) / "assets/scenes/astatic_regulator.toml");
  ASSERT_EQ(analysis.speeds.size(), 2u);
  SpinUpFigureOptions o = OptionsFor(kPages[0], true, 100.0);
  const TorqueScale scale = SpinUpTorqueScale(analysis, o);
  EXPECT_TRUE(scale.symlog);
  EXPECT_GT(scale.lobe_ratio, kSymLogLobeRatio);
  // The default scene's lobes (peaks ~950, 180, 120, 170 N/m) stay linear.
  const Scene default_scene = LoadScene(std::nullopt);
  EXPECT_FALSE(SpinUpTorqueScale(AnalyzeSpinUp(MakeSuspension(default_scene),
                                               {default_scene.spin.rho, default_scene.spin.sigma}),
                                 {})
                   .symlog);
  // The page height of the lobe below the stable speed, as a fraction of the plot's height:
  // the curve's page points left of the stable speed's marker against the zero line's page y.
  const auto lobe_fraction = [&](const figure::Figure& f) {
    const figure::Polyline* zero = nullptr;
    const figure::Polyline* curve = nullptr;
    const figure::MarkerSet* stable = nullptr;
    for (const figure::Item& item : f.items) {
      if (const auto* line = std::get_if<figure::Polyline>(&item)) {
        if (line->id == "zero line") zero = line;
        if (line->id == "Im N1") curve = line;
      } else if (const auto* m = std::get_if<figure::MarkerSet>(&item)) {
        if (m->id == "stable speeds") stable = m;
      }
    }
    EXPECT_TRUE(zero && curve && stable);
    if (!zero || !curve || !stable) return 0.0;
    double depth = 0.0;
    for (const figure::Point& p : curve->points)
      if (p.x() < stable->positions.front().x())
        depth = std::max(depth, std::abs(p.y() - zero->points.front().y()));
    return depth / curve->clip->height;
  };
  const double symlog = lobe_fraction(SpinUpFigure(analysis, o));
  o.symlog_torque = false;
  const double linear = lobe_fraction(SpinUpFigure(analysis, o));
  // Symlog: the lobe's peak p ≥ 5c lies at S ≥ log10 6 of S(max) ≈ log10(2e7): ≥ 4 % of the
  // height; linear: 1e-3 of 1e3 N/m, ~1e-6 of it. The bounds sit an order of magnitude apart.
  EXPECT_GT(symlog, 0.04);
  EXPECT_LT(linear, 0.004);
}

// On a linear Ω axis (0–300 rad/s) the stable speed 1.034 rad/s sits on the torque axis; its
// zoom shows the sign change: the zoomed curve runs at least 1 pt below and above the zoom's
// zero line (its lobe below the speed peaks at S = log10 6 of the zoom's symlog range, several
// points on any page here).
TEST(SpinUpLayout, ACrowdedSpeedGetsAZoomThatShowsItsSignChange) {
  const SpinUpAnalysis& analysis =
      AnalysisOf(fs::path(GYROPHASE_SOURCE_DIR) / "assets/scenes/astatic_regulator.toml");
  for (const PageSize& page : kPages) {
    const figure::Figure f = SpinUpFigure(analysis, OptionsFor(page, false, 100.0));
    const figure::Polyline* zoom = nullptr;
    std::vector<const figure::Polyline*> zeros;
    for (const figure::Item& item : f.items)
      if (const auto* line = std::get_if<figure::Polyline>(&item)) {
        if (line->id == "Im N1 (zoom)") zoom = line;
        if (line->id == "zero line") zeros.push_back(line);
      }
    ASSERT_TRUE(zoom) << page.name;
    ASSERT_EQ(zeros.size(), 2u) << page.name;  // the figure's and the zoom's
    const double zero_y = zeros.back()->points.front().y();
    double below = 0.0, above = 0.0;
    for (const figure::Point& p : zoom->points) {
      below = std::max(below, zero_y - p.y());
      above = std::max(above, p.y() - zero_y);
    }
    EXPECT_GT(below, 1.0) << page.name;
    EXPECT_GT(above, 1.0) << page.name;
  }
  // The default scene's speeds are far apart: no zoom.
  const Scene scene = LoadScene(std::nullopt);
  const figure::Figure plain =
      SpinUpFigure(AnalyzeSpinUp(MakeSuspension(scene), {scene.spin.rho, scene.spin.sigma}), {});
  for (const figure::Item& item : plain.items) {
    if (const auto* line = std::get_if<figure::Polyline>(&item)) {
      EXPECT_NE(line->id, "Im N1 (zoom)");
    }
  }
}

// --torque-scale overrides the rule both ways; anything but auto, linear, symlog is an input
// error naming the option.
TEST(SpinUpLayout, TorqueScaleOptionOverridesTheRule) {
  const auto scale_of = [](const std::string& value, const SpinUpAnalysis& a) {
    const FigureRequest r =
        ParseFigureRequest(FigureCommand::kSpinUp, {{"torque-scale", value}}, {"", true});
    return SpinUpTorqueScale(a, SpinUpFigureOptionsOf(r)).symlog;
  };
  const SpinUpAnalysis& astatic =
      AnalysisOf(fs::path(GYROPHASE_SOURCE_DIR) / "assets/scenes/astatic_regulator.toml");
  const SpinUpAnalysis& filter =
      AnalysisOf(fs::path(GYROPHASE_SOURCE_DIR) / "assets/scenes/filter_stationary.toml");
  EXPECT_TRUE(scale_of("auto", astatic));
  EXPECT_FALSE(scale_of("linear", astatic));
  EXPECT_TRUE(scale_of("symlog", filter));
  try {
    scale_of("log", filter);
    ADD_FAILURE() << "no error for --torque-scale log";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--torque-scale"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("auto, linear, symlog"), std::string::npos) << e.what();
  }
}

// Independent of the audit: rendered, the outermost ring of pixels is the background colour
// (within 8-bit rounding), so nothing drawn reaches the page's edge.
TEST(SpinUpLayout, TheOuterRingOfPixelsIsBackground) {
  for (const fs::path& scene : ShippedScenes()) {
    const SpinUpAnalysis& analysis = AnalysisOf(scene);
    if (analysis.torque_vanishes) continue;
    for (const bool log_omega : {false, true}) {
      SpinUpFigureOptions o = OptionsFor(kPages[1], log_omega, 60.0);
      o.style = figure::MakeStyle(figure::StyleName::kColor);
      const figure::Image image =
          testing::RendererFor(render::Backend::kOsmesa).Render(SpinUpFigure(analysis, o));
      EXPECT_EQ(testing::InkedBorderPixels(image, o.style.background), 0)
          << scene.filename() << (log_omega ? " log" : " linear");
    }
  }
}

}  // namespace
}  // namespace gyrophase::plot
