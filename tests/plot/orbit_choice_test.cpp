// The choice of drawn orbits by page spacing (plot/orbit_choice.h), against a portrait whose
// orbits are known in closed form.
//
// U2 = −z² (Q = diag(0, 0, −1), b = 0): minima at the poles, a circle of maxima on the equator,
// and two families of latitude circles, from each pole to the equator. A level U = −z0² is the
// circle z = ±z0, so the portrait's levels, even in U, are crowded near the poles on the page.
// Seen from the equator (elevation 0) a latitude circle z0 projects onto the horizontal segment
// at page height s·z0 (s: points per world unit): the page spacing of two circles is s·|Δz|, the
// family's page width is s (from the pole at height s to the equator at 0), and the chosen
// orbits should sit at heights s·j/(n + 1).

#include "plot/orbit_choice.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "figure/view.h"
#include "portrait/portrait.h"

namespace gyrophase::plot {
namespace {

Energy PolarEnergy() {
  Energy e;
  e.Q = Eigen::Vector3d(0.0, 0.0, -1.0).asDiagonal();
  e.offset = e.Q.trace() / 3.0;
  e.Q_traceless = e.Q - e.offset * Eigen::Matrix3d::Identity();
  e.L = 1.0;
  e.d = Eigen::Vector3d::UnitY();
  return e;
}

figure::View EquatorView(double side_pt) {
  return {{0.0, 0.0, figure::Point::Zero(), 1.0}, {0.0, 0.0, side_pt, side_pt}};
}

TEST(OrbitChoice, SpreadsLatitudeCirclesEvenlyOnThePageNotEvenlyInU) {
  PortraitOptions options;
  options.orbits_per_family = 12;
  const Portrait portrait = TracePortrait(PolarEnergy(), options);
  ASSERT_EQ(portrait.reeb_graph.families.size(), 2u);
  const double side = 200.0, s = side / 2.0;  // half extent 1: s points per world unit
  const std::vector<FamilyOnPage> families = MeasureFamilies(portrait, EquatorView(side), 4);
  for (const FamilyOnPage& f : families) {
    // Width: s (pole to equator). The median spacing of two nearly equal segments is their
    // vertical distance but for the few points of the shorter one near its ends: 2 %.
    EXPECT_NEAR(f.width_pt, s, 0.02 * s);
    ASSERT_EQ(f.chosen.size(), 4u);
    EXPECT_FALSE(f.thin);
    // The candidates' heights z = sqrt(1 − (k + ½)/12): the chosen one for each target j/5 is
    // the candidate nearest it in |z|.
    std::vector<double> z;
    for (int k : f.chosen)
      z.push_back(std::abs(portrait.orbits[static_cast<std::size_t>(k)].points[0].z()));
    std::sort(z.begin(), z.end());
    std::vector<double> candidates;
    for (int k = 0; k < 12; ++k) candidates.push_back(std::sqrt(1.0 - (k + 0.5) / 12.0));
    for (int j = 1; j <= 4; ++j) {
      const double target = j / 5.0;
      const double nearest = *std::min_element(
          candidates.begin(), candidates.end(),
          [&](double a, double b) { return std::abs(a - target) < std::abs(b - target); });
      EXPECT_NEAR(z[static_cast<std::size_t>(j - 1)], nearest, 1e-9) << "target " << target;
    }
  }
}

TEST(OrbitChoice, AFamilyThinnerThanTwoSpacingsIsThinAndDrawsNothing) {
  PortraitOptions options;
  options.orbits_per_family = 12;
  const Portrait portrait = TracePortrait(PolarEnergy(), options);
  // s·1 < 2·kMinOrbitSpacingPt: the whole family spans less than two spacings on the page.
  const double side = 2.0 * 1.9 * kMinOrbitSpacingPt;
  for (const FamilyOnPage& f : MeasureFamilies(portrait, EquatorView(side), 4)) {
    EXPECT_TRUE(f.thin);
    EXPECT_TRUE(f.chosen.empty());
  }
  // Room for exactly n = ⌊W / spacing⌋ − 1 orbits: W = 3.5 spacings holds 2.
  for (const FamilyOnPage& f :
       MeasureFamilies(portrait, EquatorView(2.0 * 3.5 * kMinOrbitSpacingPt), 4)) {
    EXPECT_FALSE(f.thin);
    EXPECT_EQ(f.chosen.size(), 2u);
  }
}

TEST(OrbitChoice, NoChoiceKeepsEveryOrbit) {
  PortraitOptions options;
  options.orbits_per_family = 5;
  const Portrait portrait = TracePortrait(PolarEnergy(), options);
  std::size_t chosen = 0;
  for (const FamilyOnPage& f : MeasureFamilies(portrait, EquatorView(10.0), 0)) {
    EXPECT_FALSE(f.thin);
    chosen += f.chosen.size();
  }
  EXPECT_EQ(chosen, portrait.orbits.size());
}

}  // namespace
}  // namespace gyrophase::plot
