// The averaged equations against the un-averaged rotor (dynamics/validation.h).

#include "dynamics/validation.h"

#include <gtest/gtest.h>

#include <iostream>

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

TEST(Validation, DefaultScene) {
  const ValidationResult r = ValidateScene(DefaultScene(), 60.0);
  std::cout.precision(10);
  std::cout << "settle " << r.settle << " steps " << r.full_statistics.steps << "\n";
  std::cout << "full dL " << r.full.delta_L << " drho " << r.full.delta_rho << " dsigma "
            << r.full.delta_sigma << "\n";
  std::cout << "avg  dL " << r.averaged.delta_L << " drho " << r.averaged.delta_rho
            << " dsigma " << r.averaged.delta_sigma << "\n";
  std::cout << "max errors L " << r.max_rel_error_L << " rho " << r.max_error_rho << " sigma "
            << r.max_error_sigma << " n " << r.max_error_n << "\n";
  for (std::size_t k = 0; k < r.rows.size(); k += 20) {
    const auto& row = r.rows[k];
    std::cout << row.t << "  L " << row.full.L << " " << row.averaged.L << "  n " << row.full.n.transpose()
              << " | " << row.averaged.n.transpose() << "\n";
  }
}

Scene Scaled(Scene s, double f) {
  const double I0 = s.rotor.mean_inertia;
  for (int k = 0; k < 3; ++k) s.rotor.inertia(k) = I0 + (s.rotor.inertia(k) - I0) / f;
  s.rotor.unbalance /= std::sqrt(f);
  s.rotor.gravity /= std::sqrt(f);
  return s;
}

TEST(Validation, Explore) {
  for (const char* name : {"default.toml", "static_regulator.toml", "astatic_regulator.toml",
                           "filter_stationary.toml", "anisotropic.toml", "free_body.toml"}) {
    Scene base = LoadScene(std::string(GYROPHASE_SOURCE_DIR) + "/assets/scenes/" + name);
    if (!base.spin.n) base.spin.n = Eigen::Vector3d(0.6, 0.3, 0.74);
    for (double f : {1.0, 2.0, 4.0}) {
      const Scene s = Scaled(base, f);
      const ValidationResult r = ValidateScene(s, 30.0 * f);
      std::cout << name << " f=" << f << " steps " << r.full_statistics.steps
                << " dL full/avg " << r.full.delta_L << " " << r.averaged.delta_L << " rel "
                << (r.full.delta_L - r.averaged.delta_L) / r.averaged.delta_L << "  dsigma "
                << r.full.delta_sigma << " " << r.averaged.delta_sigma << " rel "
                << (r.full.delta_sigma - r.averaged.delta_sigma) / r.averaged.delta_sigma
                << " n " << r.max_error_n << "\n";
    }
  }
}

}  // namespace
}  // namespace gyrophase
