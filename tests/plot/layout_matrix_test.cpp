// The portrait figure's layout over the matrix of issue 12 §2: every shipped scene
// (assets/scenes) × the common page sizes {2.5 in, 3.5 in, 89 mm, 7 × 5 in, 7 in} × {paper,
// colour} × cameras {default, 0,90, 0,0, 200,35}, checked with the layout audit
// (figure/layout_audit.h) — nothing off the page, no text over text, no label over a curve it
// does not name, the content centred on the page across — and, independently of the audit, on
// rendered pixels: the outer ring of pixels is background.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "figure/layout_audit.h"
#include "figure_render_test_util.h"
#include "io/scene_file.h"
#include "pipeline/scene_energy.h"
#include "plot/portrait_figure.h"

namespace gyrophase::plot {
namespace {
namespace fs = std::filesystem;

struct PageSize {
  const char* name;
  double width_in, height_in;
};
constexpr PageSize kPages[] = {{"2.5in", 2.5, 2.5},
                               {"3.5in", 3.5, 3.5},
                               {"89mm", 89.0 / 25.4, 89.0 / 25.4},
                               {"7x5in", 7.0, 5.0},
                               {"7in", 7.0, 7.0}};
constexpr std::pair<double, double> kCameras[] = {
    {50.0, 20.0}, {0.0, 90.0}, {0.0, 0.0}, {200.0, 35.0}};

// Every `stride`-th figure of the matrix is checked: GYROPHASE_LAYOUT_STRIDE (default 1, every
// figure; the asan preset sets 4, so that the sanitised suite exercises the same code on a
// quarter of the figures in CI's time).
int Stride() {
  const char* env = std::getenv("GYROPHASE_LAYOUT_STRIDE");
  return env ? std::max(1, std::atoi(env)) : 1;
}

using testing::ShippedScenes;

const Portrait& PortraitOf(const fs::path& scene) {
  static std::map<fs::path, Portrait> cache;
  auto it = cache.find(scene);
  if (it == cache.end()) {
    PortraitOptions options;
    options.orbits_per_family = kFigureOrbitsPerFamily * kFigureCandidatesPerOrbit;
    it = cache.emplace(scene, TracePortrait(EnergyFromScene(LoadScene(scene.string())), options))
             .first;
  }
  return it->second;
}

PortraitFigureOptions OptionsFor(const PageSize& page, figure::StyleName style,
                                 std::pair<double, double> camera, double dpi) {
  PortraitFigureOptions o;
  o.style = figure::MakeStyle(style);
  o.width_in = page.width_in;
  o.height_in = page.height_in;
  o.dpi = dpi;
  o.azimuth_deg = camera.first;
  o.elevation_deg = camera.second;
  o.orbits_per_family = kFigureOrbitsPerFamily;  // chosen by page spacing, as the CLI does
  return o;
}

TEST(LayoutMatrix, NothingOffThePageNoTextOverTextOrCurvesContentCentredAcross) {
  const figure::FontSet fonts;
  int figures = 0, entries = 0, label_curve = 0, index = 0;
  std::map<std::string, int> crossed_by_label;
  for (const fs::path& scene : ShippedScenes()) {
    for (const PageSize& page : kPages) {
      for (figure::StyleName style : {figure::StyleName::kPaper, figure::StyleName::kColor}) {
        for (const auto& camera : kCameras) {
          if (index++ % Stride() != 0) continue;
          const figure::Figure f =
              PortraitFigure(PortraitOf(scene), OptionsFor(page, style, camera, 100.0));
          const figure::LayoutAudit audit = figure::AuditLayout(f, fonts);
          const std::string where = scene.filename().string() + " " + page.name + " " +
                                    (style == figure::StyleName::kPaper ? "paper" : "color") +
                                    " camera " + std::to_string(camera.first) + "," +
                                    std::to_string(camera.second);
          EXPECT_EQ(audit.outside_page, 0) << where;
          EXPECT_EQ(audit.text_overlaps, 0) << where;
          // No label on a curve it does not name (class labels only where no other curve
          // crosses them, axis names off the curves, class_labels.h and body_axes.h).
          EXPECT_EQ(audit.label_curve_overlaps, 0) << where;
          // Centred across (portrait_layout.h): the drawing (sphere, arrows, names: everything
          // but the legends) when the legends are at the top or left out, the drawing and the
          // legend column together when it stands beside the sphere. The margins left and right
          // differ by at most the view's rounding to a whole pixel (0.72 pt at 100 dpi) plus
          // the legends' background boxes, 1.5 pt beyond their text.
          const auto margins = [&](bool with_legends) {
            double x0 = f.page.WidthPt(), x1 = 0.0;
            for (const figure::AuditEntry& e : audit.entries) {
              if (!with_legends && (e.names == "legend" || e.names == "background")) continue;
              x0 = std::min(x0, e.box.x);
              x1 = std::max(x1, e.box.x + e.box.width);
            }
            return std::abs(x0 - (f.page.WidthPt() - x1));
          };
          EXPECT_LE(std::min(margins(false), margins(true)), 0.72 + 2 * 1.5) << where;
          ++figures;
          entries += static_cast<int>(audit.entries.size());
          label_curve += audit.label_curve_overlaps;
          for (const figure::AuditEntry& e : audit.entries)
            for (int o : e.overlaps)
              if (e.kind == figure::AuditKind::kText &&
                  audit.entries[static_cast<std::size_t>(o)].kind == figure::AuditKind::kCurve)
                ++crossed_by_label[e.label + " by " +
                                   audit.entries[static_cast<std::size_t>(o)].label.substr(0, 6)];
        }
      }
    }
  }
  EXPECT_EQ(figures, (8 * 5 * 2 * 4 + Stride() - 1) / Stride());
  std::cout << figures << " figures, " << entries << " audited items, " << label_curve
            << " labels crossed by a curve they do not name\n";
  for (const auto& [label, count] : crossed_by_label)
    std::cout << "  " << label << ": " << count << "\n";
}

// Independent of the audit: rendered, every figure's outermost ring of pixels is the
// background colour (within 8-bit rounding), so nothing drawn reaches the page's edge.
TEST(LayoutMatrix, TheOuterRingOfPixelsIsBackground) {
  int index = 0;
  for (const fs::path& scene : ShippedScenes()) {
    for (const PageSize& page : {kPages[0], kPages[3]}) {
      for (const auto& camera : kCameras) {
        if (index++ % Stride() != 0) continue;
        const PortraitFigureOptions o = OptionsFor(page, figure::StyleName::kColor, camera, 60.0);
        const figure::Image image = testing::RendererFor(render::Backend::kOsmesa)
                                        .Render(PortraitFigure(PortraitOf(scene), o));
        EXPECT_EQ(testing::InkedBorderPixels(image, o.style.background), 0)
            << scene.filename() << " " << page.name << " camera " << camera.first << ","
            << camera.second;
      }
    }
  }
}

// The whole-sphere projections (portrait_figure.h, Projection) over every shipped scene × {3.5 in,
// 7 × 5 in} × {default camera, 200,35}: the same audit, and independently of it the outer ring of
// pixels.
TEST(LayoutMatrix, WholeSphereProjectionsKeepTheSameRules) {
  const figure::FontSet fonts;
  int index = 0, figures = 0;
  for (const fs::path& scene : ShippedScenes()) {
    for (Projection projection : {Projection::kTwoHemispheres, Projection::kEqualArea}) {
      for (const PageSize& page : {kPages[1], kPages[3]}) {
        for (const auto& camera : {kCameras[0], kCameras[3]}) {
          if (index++ % Stride() != 0) continue;
          PortraitFigureOptions o = OptionsFor(page, figure::StyleName::kPaper, camera, 72.0);
          o.projection = projection;
          const figure::Figure f = PortraitFigure(PortraitOf(scene), o);
          const figure::LayoutAudit audit = figure::AuditLayout(f, fonts);
          const std::string where = scene.filename().string() + " " + page.name + " " +
                                    ToString(projection) + " camera " +
                                    std::to_string(camera.first);
          EXPECT_EQ(audit.outside_page, 0) << where;
          EXPECT_EQ(audit.text_overlaps, 0) << where;
          EXPECT_EQ(audit.label_curve_overlaps, 0) << where;
          EXPECT_EQ(f.views.size(), projection == Projection::kTwoHemispheres ? 2u : 1u) << where;
          const figure::Image image = testing::RendererFor(render::Backend::kOsmesa).Render(f);
          EXPECT_EQ(testing::InkedBorderPixels(image, o.style.background), 0) << where;
          ++figures;
        }
      }
    }
  }
  EXPECT_EQ(figures, (8 * 2 * 2 * 2 + Stride() - 1) / Stride());
}

}  // namespace
}  // namespace gyrophase::plot
