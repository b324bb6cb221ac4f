// The averaged equations against the un-averaged rotor (dynamics/validation.h): a closed-form
// case, the shipped scenes, the error's proportion to the small parameters, and the printed
// paper's misprints.

#include "dynamics/validation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <string>

#include "pipeline/scene_validity.h"
#include "test_scenes.h"

namespace gyrophase {
namespace {

using testing::DefaultScene;

ValidationResult ValidateScene(const Scene& scene, double t_end) {
  const SceneProblem problem = MakeSceneProblem(scene);
  const FullRotorEquations full(scene.rotor, scene.suspension);
  ValidationOptions o;
  o.t_end = t_end;
  return Validate(full, problem.equations, {problem.initial.K, problem.initial.n}, o);
}

Scene Shipped(const std::string& name) {
  Scene s = LoadScene(std::string(GYROPHASE_SOURCE_DIR) + "/assets/scenes/" + name);
  if (!s.spin.n) s.spin.n = Eigen::Vector3d(0.6, 0.3, 0.74);  // the default scene's
  return s;
}

double Relative(double got, double expected) {
  return std::abs(got - expected) / std::abs(expected);
}

// The small parameters divided by f: (C − A)/A (the moments' spread about I0), e² and Mge
// (e by √f, g by √f). The slow motion is then the same in the time f·t.
Scene Scaled(Scene s, double f) {
  const double I0 = s.rotor.mean_inertia;
  for (int k = 0; k < 3; ++k) s.rotor.inertia(k) = I0 + (s.rotor.inertia(k) - I0) / f;
  s.rotor.unbalance /= std::sqrt(f);
  s.rotor.gravity /= std::sqrt(f);
  return s;
}

// (a) A spherical rotor (A = B = C) on a passive damped suspension V = k + c p/(1 + T_f p)
// (the rational regulator v = (c/k1) p/(1 + T_f p); T_f = 1e-4 s keeps it proper). Then n only
// precesses about d (h' = (e² Im N1/L) h(1 − h²) is of the order of ΔL/L, 2e-3 here, inside the
// tolerance), and with W = p²V/(p² + V/M) (paper (1.4)) written out here by hand:
//   L' = −e²(1 − h²) Im W(jΩ),   σ' = −Mge h / L.
// Over 20 s the un-averaged changes agree with these closed forms to 1e-2 (the averaging
// error, of the order of the slow rates over the spin, here below 1e-3).
void ExpectClosedForm(double gain) {
  Scene s = DefaultScene();
  s.rotor.inertia = Eigen::Vector3d::Constant(s.rotor.mean_inertia);
  const double k = 100.0, c = 2.0, T_f = 1e-4;
  for (ChannelParameters& axis : s.suspension) {
    axis.k0 = k;
    axis.kappa = 1.0;
    axis.regulator = {};
    axis.regulator.kind = RegulatorKind::kRational;
    axis.regulator.numerator = {0.0, c / k};
    axis.regulator.denominator = {1.0, T_f};
    axis.gain = gain;
  }
  const double omega = *s.spin.omega, M = s.rotor.mass, e = s.rotor.unbalance;
  const std::complex<double> p(0.0, omega);
  const std::complex<double> V = k + c * p / (1.0 + T_f * p);
  const std::complex<double> W = p * p * V / (p * p + V / M);
  const SceneProblem problem = MakeSceneProblem(s);
  const double h = problem.initial.n.normalized().dot(s.rotor.unbalance_direction.normalized());
  const double L = s.rotor.mean_inertia * omega, Mge = M * s.rotor.gravity * e;
  const ValidationResult r = ValidateScene(s, 20.0);
  const double span = 20.0 - r.settle;
  const double dL = -e * e * (1.0 - h * h) * gain * W.imag() * span;
  const double dsigma = -Mge * h / L * span;
  std::cout << "gain " << gain << ": closed form dL " << dL << " dsigma " << dsigma
            << "; un-averaged " << r.full.delta_L << " " << r.full.delta_sigma << "\n";
  EXPECT_LE(Relative(r.full.delta_L, dL), 1e-2);
  EXPECT_LE(Relative(r.full.delta_sigma, dsigma), 1e-2);
}

TEST(Validation, PassiveDampedSphericalRotorAgainstItsClosedForm) { ExpectClosedForm(1.0); }

// A gain g on every axis multiplies W, and so L', by g; the weight, and so σ', stays.
TEST(Validation, AGainMultipliesWAndNotTheWeight) { ExpectClosedForm(1.5); }

// (b) The shipped scenes away from a stationary speed (where L changes at the rate of the
// averaged L' = −e²(1 − h²) Im N1, not at the rate of its error): the changes of L and σ agree
// to within the rotor's splitting (C − A)/I0 = 0.095, the first-order error of averaging on
// this triaxial rotor. Measured on the shipped scenes that pass every averaging check
// (docs/model.md §6): ΔL within 4.1 %, Δσ within a few % (Δσ is a small net of σ's swing over
// the nutation, so the nutation's phase error weighs on it). The 1e-2 of the
// issue is reached as the splitting shrinks: 1.1 % at a quarter of it (test (c)), 9e-6 for the
// same suspension on a spherical rotor.
TEST(Validation, ShippedScenesAgreeWithinTheirSmallParameter) {
  for (const char* name : {"static_regulator.toml", "major_axis.toml", "middle_axis.toml"}) {
    SCOPED_TRACE(name);
    const Scene s = Shipped(name);
    ASSERT_TRUE(ValidityOfScene(s, ValidityScope::kRotor).AllOk());  // the averaging checks pass
    const ValidationResult r = ValidateScene(s, 30.0);
    const double splitting =
        (s.rotor.inertia.maxCoeff() - s.rotor.inertia.minCoeff()) / s.rotor.mean_inertia;
    std::cout << name << ": dL " << r.full.delta_L << " / " << r.averaged.delta_L << ", dsigma "
              << r.full.delta_sigma << " / " << r.averaged.delta_sigma << "\n";
    EXPECT_LE(Relative(r.full.delta_L, r.averaged.delta_L), splitting);
    EXPECT_LE(Relative(r.full.delta_sigma, r.averaged.delta_sigma), splitting);
  }
}

// (c) The hallmark that both models are right: with the small parameters divided by f and the
// span stretched by f, the relative error of ΔL and the largest error of n fall like 1/f. The
// ratio of successive errors (f = 1 → 2 → 4) lies in [1.6, 2.4] (2 ± 20 %: the second-order
// terms are a fifth of the first at f = 1).
TEST(Validation, TheErrorFallsLikeTheSmallParameter) {
  const Scene base = Shipped("static_regulator.toml");
  double previous_L = 0.0, previous_n = 0.0;
  for (double f : {1.0, 2.0, 4.0}) {
    const ValidationResult r = ValidateScene(Scaled(base, f), 30.0 * f);
    const double error_L = Relative(r.full.delta_L, r.averaged.delta_L);
    std::cout << "f = " << f << ": ΔL relative error " << error_L << ", n error " << r.max_error_n
              << " rad\n";
    if (f > 1.0) {
      EXPECT_GE(previous_L / error_L, 1.6);
      EXPECT_LE(previous_L / error_L, 2.4);
      EXPECT_GE(previous_n / r.max_error_n, 1.6);
      EXPECT_LE(previous_n / r.max_error_n, 2.4);
    }
    previous_L = error_L;
    previous_n = r.max_error_n;
  }
}

// The averaging checks' bound means what it says: past it (the small parameters scaled up by 2
// and 3, the splitting at 0.19 and 0.29 against the bound 0.1) the checks fail and the error of
// the averaged ΔL keeps growing: 4.1 % → 6.8 % → 7.1 % (the second-order terms already bend it
// at these sizes, so it is not in proportion any more).
TEST(Validation, TheErrorGrowsPastTheAveragingBound) {
  const Scene base = Shipped("static_regulator.toml");
  double previous = [&] {
    const ValidationResult r = ValidateScene(base, 30.0);
    return Relative(r.full.delta_L, r.averaged.delta_L);
  }();
  for (double f : {0.5, 1.0 / 3.0}) {
    const Scene s = Scaled(base, f);
    const Validity validity = ValidityOfScene(s, ValidityScope::kRotor);
    EXPECT_FALSE(validity.AllOk());
    const ValidationResult r = ValidateScene(s, 30.0 * f);
    const double error = Relative(r.full.delta_L, r.averaged.delta_L);
    std::cout << "small parameters x" << 1.0 / f << ": ΔL relative error " << error
              << " (before: " << previous << ")\n";
    EXPECT_GE(error, f == 0.5 ? 1.5 * previous : previous);
    previous = error;
  }
}

// (c, continued) Halving e alone: on a spherical rotor the error of ΔL is set by the unbalance
// (the only small parameter left) and falls; on the triaxial rotor it is set by the splitting
// (the averaged L' takes W at Ω = L/I0, the body turns e at L nᵀJ⁻¹n) and stays.
TEST(Validation, HalvingTheUnbalanceAloneHelpsOnlyASphericalRotor) {
  for (bool spherical : {true, false}) {
    SCOPED_TRACE(spherical ? "spherical" : "triaxial");
    Scene s = Shipped("static_regulator.toml");
    if (spherical) s.rotor.inertia = Eigen::Vector3d::Constant(s.rotor.mean_inertia);
    const ValidationResult r1 = ValidateScene(s, 30.0);
    s.rotor.unbalance /= 2.0;
    const ValidationResult r2 = ValidateScene(s, 30.0);
    const double e1 = Relative(r1.full.delta_L, r1.averaged.delta_L);
    const double e2 = Relative(r2.full.delta_L, r2.averaged.delta_L);
    std::cout << (spherical ? "spherical" : "triaxial") << ": ΔL relative error " << e1 << " -> "
              << e2 << " with e / 2\n";
    if (spherical)
      EXPECT_GE(e1 / e2, 1.6);
    else
      EXPECT_LE(std::abs(e1 / e2 - 1.0), 0.2);
  }
}

// (d) The printed paper's misprints would have been caught: with its sign of the gravity term
// of σ' (+Mge h instead of −Mge h, docs/model.md §5), the isotropic σ' = −Mge h/L reverses, so
// the paper's Δσ is minus the corrected one; and its (2.6) without the factor (1 + T²Ω²) gives
// a spin-up rate (1 + T²Ω²) = 7.25 times too small on a T1 = T regulator at Ω = 50 rad/s.
// Against the un-averaged rotor both are off by far more (204 %, 620 %) than the corrected
// equations (3.6 %, 0.6 %, within the splitting 0.095). The printed forms are the corrected
// ones transformed (Δσ → −Δσ, ΔL → ΔL/7.25), so what can fail here is the corrected
// agreement; the assertions on the printed forms state the size of their disagreement.
TEST(Validation, ThePrintedPapersSignsDisagreeWithTheRotor) {
  Scene s = Shipped("static_regulator.toml");
  for (ChannelParameters& axis : s.suspension) axis.regulator.T1 = axis.regulator.T;
  const ValidationResult r = ValidateScene(s, 30.0);
  const double sigma_corrected = Relative(r.full.delta_sigma, r.averaged.delta_sigma);
  const double sigma_paper = Relative(r.full.delta_sigma, -r.averaged.delta_sigma);
  const double T = s.suspension[0].regulator.T, omega = *s.spin.omega;
  const double L_corrected = Relative(r.full.delta_L, r.averaged.delta_L);
  const double L_paper =
      Relative(r.full.delta_L, r.averaged.delta_L / (1.0 + T * T * omega * omega));
  std::cout << "corrected: Δσ " << sigma_corrected << ", ΔL " << L_corrected << "; printed: Δσ "
            << sigma_paper << ", ΔL " << L_paper << " (relative errors)\n";
  EXPECT_LE(sigma_corrected, 0.095);
  EXPECT_GE(sigma_paper, 1.9);
  EXPECT_LE(L_corrected, 0.095);
  EXPECT_GE(L_paper, 5.0);
}

}  // namespace
}  // namespace gyrophase
