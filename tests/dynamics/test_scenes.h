#pragma once
// Scenes and helpers shared by the dynamics tests. Every scene starts from the built-in
// default scene (assets/scenes/default.toml: A, B, C = 1, 1.05, 1.1 kg·m², I0 = 1.05 kg·m²,
// M = 1 kg, an isotropic static regulator with a selective filter tuned to 50 rad/s).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dynamics/simulation.h"
#include "io/scene_file.h"
#include "pipeline/scene_problem.h"
#include "pipeline/scene_suspension.h"

namespace gyrophase::testing {

inline Scene DefaultScene() { return ParseScene(DefaultSceneText(), "default"); }

// Runs `f`, expects an InputError and returns its message (a test failure, and "", otherwise).
template <typename F>
std::string InputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

// The stable stationary speed of the default suspension (`gyrophase spinup`), rad/s.
constexpr double kFilterStableSpeed = 50.13808621622852;

// A channel with the default static regulator but no filter, and a passive channel.
inline ChannelParameters StaticChannel() {
  ChannelParameters c = DefaultScene().suspension[0];
  c.regulator.filter.reset();
  return c;
}
inline ChannelParameters PassiveChannel() {
  ChannelParameters c = DefaultScene().suspension[0];
  c.regulator.kind = RegulatorKind::kPassive;
  c.regulator.filter.reset();
  return c;
}

// The scene's initial state with the spin Ω instead of its own.
inline AveragedState StateAt(const Scene& scene, double omega) {
  const double L = scene.rotor.mean_inertia * omega, rho = scene.spin.rho, sigma = scene.spin.sigma;
  AveragedState s;
  s.K = L * Eigen::Vector3d(std::sin(rho) * std::cos(sigma), std::sin(rho) * std::sin(sigma),
                            std::cos(rho));
  s.n = scene.spin.n.value_or(Eigen::Vector3d::UnitZ()).normalized();
  return s;
}

inline double RelativeError(double value, double reference) {
  return std::abs(value - reference) / std::abs(reference);
}

// The default scene at its stable stationary speed (50.138 rad/s), without the [portrait]
// overrides: portraits, drifts and simulations then all use the rotor's own L, Mge and e² Re N1.
inline Scene StationaryScene() {
  Scene scene = DefaultScene();
  scene.spin.omega.reset();  // "stationary"
  scene.portrait = {};
  return scene;
}

// A nearly spherical rotor whose gravity term competes with its inertia splitting, the
// unbalance close to the middle axis: the portrait has seam orbits (docs/model.md §4, Fig. 2);
// from a start between the two saddle levels h changes sign and ⟨h⟩ is small.
inline Scene SeamScene() {
  Scene scene = StationaryScene();
  scene.rotor.inertia = {1.0, 1.0002, 1.0004};  // kg·m²
  scene.rotor.mean_inertia = scene.rotor.inertia.sum() / 3.0;
  scene.rotor.unbalance = 0.024;  // m
  return scene;
}

}  // namespace gyrophase::testing
