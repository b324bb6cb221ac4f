// The simulation at the stable stationary speed of an isotropic suspension against the
// portrait solver (portrait/): from the same start, n must run along the orbit the portrait
// traces (same class, same period), with U2 and |n| conserved, and the long-run mean σ' must
// be the portrait's mean σ drift rate −(Mge/L)⟨h⟩ of that orbit.

#include <gtest/gtest.h>

#include <iostream>

#include "pipeline/scene_energy.h"
#include "portrait/orbit_family.h"
#include "portrait/portrait.h"
#include "test_scenes.h"

namespace gyrophase {
namespace {

using testing::SeamScene;
using testing::StationaryScene;

// seam iff nx, ny, nz and h all change sign along the run (docs/model.md §4).
OrbitClass ClassOfTheRun(const Trajectory& trajectory) {
  Eigen::Vector4d lo = Eigen::Vector4d::Constant(1.0), hi = Eigen::Vector4d::Constant(-1.0);
  for (const TrajectorySample& s : trajectory.samples) {
    const Eigen::Vector4d v(s.state.n.x(), s.state.n.y(), s.state.n.z(), s.observed.h);
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (lo.array() < 0.0).all() && (hi.array() > 0.0).all() ? OrbitClass::kSeam
                                                              : OrbitClass::kCenter;
}

struct CrossCheck {
  Orbit orbit;            // the portrait's
  Trajectory trajectory;  // the simulation's
  std::vector<double> periods;
  double U2_drift = 0.0, norm_error = 0.0, mean_sigma_rate = 0.0;
};

constexpr int kPeriods = 1000;

CrossCheck SimulateAlong(const Orbit& orbit, const SceneProblem& problem) {
  CrossCheck c{orbit, {}, {}};
  AveragedState initial = problem.initial;
  initial.n = orbit.points.front();  // the portrait's start point
  SimulationOptions options;
  options.t_end = kPeriods * orbit.period;  // an exact number of portrait periods
  options.dt = orbit.period / 8.0;
  options.rtol = 1e-12;
  options.atol = 1e-12;
  // The plane n · v0 = 0 contains n0 and is crossed upwards there, once per period. Tilted by
  // 1e-12 towards n0, so that n0 lies just past it (g(0) = 1e-12 > 0) rather than on it to
  // rounding, where the sign of g(0) — and with it a spurious crossing at t ≈ 0, which CVODE
  // refuses — would depend on the last bit of v0; the first period is then short by about
  // 1e-12 s, far below the tolerance.
  options.section_normal =
      problem.equations.Rates(initial).n_dot.normalized() + 1e-12 * initial.n.normalized();
  c.trajectory = Simulate(problem.equations, initial, options);
  double previous = 0.0;
  for (const SectionCrossing& x : c.trajectory.section_crossings)
    if ((x.n - initial.n).norm() < 1e-3) {  // near n0: the return, not another crossing
      c.periods.push_back(x.t - previous);
      previous = x.t;
    }
  const auto& s = c.trajectory.samples;
  for (const TrajectorySample& sample : s) {
    c.U2_drift = std::max(c.U2_drift, testing::RelativeError(sample.observed.U2, orbit.U));
    c.norm_error = std::max(c.norm_error, std::abs(sample.state.n.norm() - 1.0));
  }
  c.mean_sigma_rate =
      (s.back().observed.sigma - s.front().observed.sigma) / (s.back().t - s.front().t);
  return c;
}

void ExpectAgreement(const CrossCheck& c, const char* name) {
  const Orbit& orbit = c.orbit;
  double worst_period = 0.0;
  for (double p : c.periods)
    worst_period = std::max(worst_period, testing::RelativeError(p, orbit.period));
  std::cout << "[ measured ] " << name << " orbit (" << ToString(orbit.orbit_class)
            << "), portrait period " << orbit.period << " s, worst simulated period error "
            << worst_period << " over " << c.periods.size() << " periods; U2 drift " << c.U2_drift
            << ", max ||n| − 1| " << c.norm_error << "; mean σ' " << c.mean_sigma_rate
            << " rad/s vs portrait " << orbit.mean_sigma_rate << " rad/s (relative "
            << testing::RelativeError(c.mean_sigma_rate, orbit.mean_sigma_rate) << ")\n";
  EXPECT_EQ(ClassOfTheRun(c.trajectory), orbit.orbit_class);
  EXPECT_GE(c.periods.size(), static_cast<size_t>(kPeriods - 1));  // the last may be at t_end
  const double kPeriodTolerance = 1e-8;  // the requirement, relative
  EXPECT_LT(worst_period, kPeriodTolerance);
  const double kConservation = 1e-9;  // the requirement
  EXPECT_LT(c.U2_drift, kConservation);
  EXPECT_LT(c.norm_error, kConservation);
  // Over exactly kPeriods portrait periods the mean of σ' = −(Mge/L)h is the one-period mean;
  // the phase error of the run (~1e-9 T) leaves far less than 1e-6 of it.
  const double kDriftTolerance = 1e-6;  // relative
  EXPECT_LT(testing::RelativeError(c.mean_sigma_rate, orbit.mean_sigma_rate), kDriftTolerance);
}

PortraitOptions TopologyOnly() {
  PortraitOptions options;
  options.orbits_per_family = 0;
  return options;
}

TEST(PortraitCrossCheck, EnergyCoefficientsAgree) {
  const Scene scene = StationaryScene();
  const SceneProblem problem = MakeSceneProblem(scene);
  const EnergyCoefficients portrait = EnergyCoefficientsFromScene(scene);
  const EnergyCoefficients ours = problem.equations.FrozenEnergy(problem.initial);
  const double kRoundoff = 1e-13;  // relative: the same formulas, evaluated apart
  EXPECT_LT(testing::RelativeError(ours.kinetic_moment, portrait.kinetic_moment), kRoundoff);
  EXPECT_LT(testing::RelativeError(ours.gravity_moment, portrait.gravity_moment), kRoundoff);
  EXPECT_LT(testing::RelativeError(ours.cos_rho, portrait.cos_rho), kRoundoff);
  EXPECT_LT(testing::RelativeError(ours.suspension_term, portrait.suspension_term), kRoundoff);
}

TEST(PortraitCrossCheck, CentreOrbitOfTheDefaultScene) {
  const Scene scene = StationaryScene();
  const SceneProblem problem = MakeSceneProblem(scene);
  const Energy energy = EnergyFromScene(scene);
  const Portrait portrait = TracePortrait(energy, TopologyOnly());
  const Orbit orbit = OrbitThrough(energy, portrait.equilibria, portrait.reeb_graph, *scene.spin.n);
  ExpectAgreement(SimulateAlong(orbit, problem), "default-scene");
}

TEST(PortraitCrossCheck, SeamOrbit) {
  const Scene scene = SeamScene();
  const SceneProblem problem = MakeSceneProblem(scene);
  const Energy energy = EnergyFromScene(scene);
  const Portrait portrait = TracePortrait(energy, TopologyOnly());
  int seam = -1;
  for (size_t f = 0; f < portrait.reeb_graph.families.size(); ++f)
    if (portrait.reeb_graph.families[f].orbit_class == OrbitClass::kSeam)
      seam = static_cast<int>(f);
  ASSERT_GE(seam, 0) << "the portrait of this scene has no seam family";
  const OrbitFamily& family = portrait.reeb_graph.families[static_cast<size_t>(seam)];
  const Orbit orbit = OrbitAtLevel(energy, portrait.equilibria, portrait.reeb_graph, seam,
                                   0.5 * (family.U_min + family.U_max));
  ExpectAgreement(SimulateAlong(orbit, problem), "seam");
}

}  // namespace
}  // namespace gyrophase
