// The portrait's magnified inset (plot/portrait_inset.h) on a shipped scene whose seam band is
// thinner than a line at 3.5 in (assets/scenes/anisotropic.toml): the family is found thin on
// the main view, the inset magnifies it until it holds orbits clear of its bounds, and the
// figure neither lists a class nor leaves a thin family unmentioned.

#include "plot/portrait_inset.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "figure/layout_audit.h"
#include "figure/view.h"
#include "io/scene_file.h"
#include "pipeline/scene_energy.h"
#include "plot/orbit_choice.h"
#include "plot/portrait_figure.h"

namespace gyrophase::plot {
namespace {

const Portrait& Anisotropic() {
  static const Portrait portrait = [] {
    PortraitOptions options;
    options.orbits_per_family = kFigureOrbitsPerFamily * kFigureCandidatesPerOrbit;
    return TracePortrait(EnergyFromScene(LoadScene(std::string(GYROPHASE_SOURCE_DIR) +
                                                   "/assets/scenes/anisotropic.toml")),
                         options);
  }();
  return portrait;
}

int SeamFamily(const Portrait& p) {
  for (std::size_t f = 0; f < p.reeb_graph.families.size(); ++f)
    if (p.reeb_graph.families[f].orbit_class == OrbitClass::kSeam) return static_cast<int>(f);
  return -1;
}

TEST(PortraitInset, MagnifiesAThinSeamBandUntilItHoldsOrbits) {
  const Portrait& portrait = Anisotropic();
  const int seam = SeamFamily(portrait);
  ASSERT_GE(seam, 0);
  PortraitFigureOptions options;
  options.orbits_per_family = kFigureOrbitsPerFamily;
  const figure::Figure f = PortraitFigure(portrait, options);
  // Thin on the main view: narrower than two orbit spacings.
  const FamilyOnPage main =
      MeasureFamilies(portrait, f.views[0], kFigureOrbitsPerFamily)[static_cast<std::size_t>(seam)];
  EXPECT_TRUE(main.thin);
  ASSERT_EQ(f.views.size(), 2u) << "no inset";
  // In the inset's view the band is as wide as the magnification says (the same projection at
  // M times the scale: page widths scale by M, to the medians' sampling, 5 %), and no longer
  // thin.
  const FamilyOnPage inset =
      MeasureFamilies(portrait, f.views[1], kFigureOrbitsPerFamily)[static_cast<std::size_t>(seam)];
  const double magnification =
      figure::PointsPerWorldUnit(f.views[1]) / figure::PointsPerWorldUnit(f.views[0]);
  EXPECT_NEAR(inset.width_pt, magnification * main.width_pt, 0.05 * inset.width_pt);
  EXPECT_FALSE(inset.thin);
  EXPECT_GE(inset.chosen.size(), 1u);
  // The caption states the magnification.
  bool caption = false;
  for (const figure::Item& item : f.items)
    if (const auto* t = std::get_if<figure::Text>(&item))
      caption |= t->utf8 == "\u00d7" + std::to_string(std::lround(magnification));
  EXPECT_TRUE(caption);
  // Nothing of the inset leaves the page or lands on a text.
  const figure::LayoutAudit audit = figure::AuditLayout(f, figure::FontSet());
  EXPECT_EQ(audit.outside_page, 0);
  EXPECT_EQ(audit.text_overlaps, 0);
  for (const std::string& note : f.notes) EXPECT_EQ(note.find("seam"), std::string::npos) << note;
}

TEST(PortraitInset, AThinFamilyWithoutRoomForAnInsetIsNamedInANote) {
  PortraitOptions traced;
  traced.orbits_per_family = kFigureOrbitsPerFamily * kFigureCandidatesPerOrbit;
  PortraitFigureOptions options;
  options.orbits_per_family = kFigureOrbitsPerFamily;
  options.width_in = options.height_in = 2.0;  // the inset cannot keep the sphere at 70 %
  const figure::Figure f = PortraitFigure(Anisotropic(), options);
  EXPECT_EQ(f.views.size(), 1u);
  const bool named = std::any_of(f.notes.begin(), f.notes.end(), [](const std::string& n) {
    return n.find("the seam orbits (3)") != std::string::npos;
  });
  EXPECT_TRUE(named);
  // The legend lists no seam orbits: none can be seen.
  for (const figure::Item& item : f.items) {
    if (const auto* t = std::get_if<figure::Text>(&item)) {
      EXPECT_EQ(t->utf8.find("seam orbit"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace gyrophase::plot
