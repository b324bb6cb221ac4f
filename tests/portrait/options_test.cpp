// The Options structs of the portrait's algorithms are validated before anything runs: a bad
// option is an InputError naming the struct, the option, its value and what is allowed.

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "model/error.h"
#include "portrait/equilibria.h"
#include "portrait/orbit.h"
#include "portrait/separatrix.h"

namespace gyrophase {
namespace {

template <typename Options>
std::string ErrorOf(const Options& options) {
  try {
    Validate(options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(AlgorithmOptions, DefaultsAreValid) {
  EXPECT_NO_THROW(Validate(EquilibriumOptions{}));
  EXPECT_NO_THROW(Validate(SeparatrixOptions{}));
  EXPECT_NO_THROW(Validate(OrbitOptions{}));
}

TEST(AlgorithmOptions, BadOptionsNameTheStructTheOptionAndTheValue) {
  EquilibriumOptions e;
  e.merge_distance = -1.0;
  EXPECT_EQ(ErrorOf(e),
            "EquilibriumOptions::merge_distance = -1: allowed: a positive number below 1");
  e = {};
  e.max_newton_iterations = 0;
  EXPECT_EQ(ErrorOf(e), "EquilibriumOptions::max_newton_iterations = 0: allowed: at least 1");
  SeparatrixOptions s;
  s.start_distance = 0.0;
  EXPECT_EQ(ErrorOf(s),
            "SeparatrixOptions::start_distance = 0: allowed: a distance in (0, 0.5) rad");
  s = {};
  s.level_tolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ErrorOf(s).find("SeparatrixOptions::level_tolerance = nan"), std::string::npos);
  OrbitOptions o;
  o.max_steps = 0;
  EXPECT_EQ(ErrorOf(o), "OrbitOptions::max_steps = 0: allowed: at least 1");
  o = {};
  o.max_point_spacing = 2.0;
  EXPECT_EQ(ErrorOf(o), "OrbitOptions::max_point_spacing = 2: allowed: a spacing in (0, 1) rad");
}

// The algorithms check their options first: a bad option is reported even where the input
// alone would have been fine.
TEST(AlgorithmOptions, TheAlgorithmsValidateBeforeTheyRun) {
  EnergyCoefficients c;
  c.inertia = {1.0, 1.2, 1.5};
  const Energy energy = MakeEnergy(c);
  OrbitOptions o;
  o.step_tolerance = 0.0;
  EXPECT_THROW(TraceClosedOrbit(energy, {1.0, 0.1, 0.0}, o), InputError);
  EquilibriumOptions e;
  e.degeneracy_tolerance = 0.0;
  EXPECT_THROW(FindEquilibria(energy, e), InputError);
}

}  // namespace
}  // namespace gyrophase
