// The scene keys' domains at parse time (io/scene_domain.h): positions carried into Scene for
// later checks, directions of any magnitude, integers that are not exactly doubles, the
// unbalance bounded by the rotor's size, and the allowed text of a domain.

#include "io/scene_domain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/scene_file.h"

namespace gyrophase {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseScene(text, "t.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneDomain, PositionsOfEveryKeyAndTable) {
  const Scene s = ParseScene("[rotor]\nmass = 2\n\n[spin]\nomega = \"stationary\"\n", "t.toml");
  EXPECT_EQ(s.Where("[rotor] mass"), "t.toml:2:8");
  EXPECT_EQ(s.Where("[spin] omega"), "t.toml:5:9");
  EXPECT_EQ(s.Where("[spin]"), "t.toml:4:1");
  EXPECT_EQ(s.Where("[spin] n"), "t.toml:4:1");  // missing: where its table starts
  EXPECT_EQ(s.Where("[portrait] kinetic_moment"), "t.toml");
  const Scene d = LoadScene(std::nullopt);
  EXPECT_EQ(d.Where("[suspension.filter] Q").rfind("default:", 0), 0u);
}

TEST(SceneDomain, DirectionsOfAnyFiniteMagnitude) {
  const double h = std::sqrt(0.5);
  for (const char* v : {"[1e300, 1e300, 0]", "[1e-300, 1e-300, 0]", "[1.7e308, 1.7e308, 0]"}) {
    const Scene s = ParseScene(
        std::string("[rotor]\nunbalance_direction = ") + v + "\n[spin]\nn = " + v + "\n", "t.toml");
    EXPECT_NEAR(s.rotor.unbalance_direction.x(), h, 1e-15) << v;
    EXPECT_NEAR(s.rotor.unbalance_direction.y(), h, 1e-15) << v;
    EXPECT_NEAR(s.spin.n->norm(), 1.0, 1e-15) << v;
  }
  const Scene tiny = ParseScene("[rotor]\nunbalance_direction = [5e-324, 0, 0]\n", "t.toml");
  EXPECT_EQ(tiny.rotor.unbalance_direction, Eigen::Vector3d(1, 0, 0));
  EXPECT_NE(ErrorOf("[rotor]\nunbalance_direction = [0, -0.0, 0]\n").find("zero vector"),
            std::string::npos);
}

TEST(SceneDomain, IntegersBeyondTwoToThe53AreErrors) {
  EXPECT_EQ(ParseScene("[spin]\nomega = 9007\n", "t.toml").spin.omega, 9007.0);
  for (const char* text :
       {"[rotor]\nmass = 9007199254740993\n", "[rotor]\nmass = -9223372036854775808\n",
        "[rotor]\ninertia = [1, 1, 9007199254740993]\n",
        "[suspension]\nregulator = \"rational\"\nnumerator = [9007199254740993]\n"}) {
    const std::string message = ErrorOf(text);
    EXPECT_EQ(message.rfind("t.toml:", 0), 0u) << message;
    EXPECT_NE(message.find("2^53"), std::string::npos) << message;
    EXPECT_NE(message.find("write it as a float"), std::string::npos) << message;
  }
  // 2^53 is exact: the domain decides.
  const std::string exact = ErrorOf("[rotor]\nmass = 9007199254740992\n");
  EXPECT_NE(exact.find("t.toml:2:8: [rotor] mass = 9007199254740992: out of range"),
            std::string::npos)
      << exact;
  // Beyond int64: a TOML error at the value.
  EXPECT_EQ(ErrorOf("[rotor]\nmass = 99999999999999999999\n").rfind("t.toml:2:", 0), 0u);
}

TEST(SceneDomain, UnbalanceAtMostTheRadiusOfGyration) {
  // I0 = 1.05, M = 1e4: sqrt(I0 / M) = 0.0102 m.
  EXPECT_NO_THROW(ParseScene("[rotor]\nmass = 1e4\nunbalance = 0.0102\n", "t.toml"));
  const std::string e = ErrorOf("[rotor]\nmass = 1e4\nunbalance = 0.0103\n");
  EXPECT_NE(e.find("t.toml:3:13: [rotor] unbalance = 0.0103: the unbalance e = 0.0103 m "
                   "exceeds the radius of gyration"),
            std::string::npos)
      << e;
  // Without the unbalance key (e = 0.01), the key that made the rotor small is named.
  const std::string m = ErrorOf("[rotor]\nmean_inertia = 1e-9\n");
  EXPECT_EQ(m.rfind("t.toml:2:16: [rotor] mean_inertia = ", 0), 0u) << m;
  EXPECT_NE(m.find("radius of gyration"), std::string::npos) << m;
}

TEST(SceneDomain, OutOfRangeNamesTheBoundsAndTheReason) {
  const std::string e = ErrorOf("[suspension.filter]\nQ = 5e-324\n");
  EXPECT_EQ(e.rfind("t.toml:2:5: [suspension.filter] Q = ", 0), 0u) << e;
  EXPECT_NE(e.find(": out of range; allowed: a number in [0.01, 10000] (the quality factor"),
            std::string::npos)
      << e;
  EXPECT_EQ(
      io::scene_domain::kTimeConstant.Allowed().rfind("0 or a number in [1e-06, 1000] s (", 0), 0u);
  EXPECT_TRUE(io::scene_domain::kTimeConstant.Contains(0.0));
  EXPECT_FALSE(io::scene_domain::kTimeConstant.Contains(1e-7));
  EXPECT_FALSE(io::scene_domain::kMass.Contains(0.0));
}

}  // namespace
}  // namespace gyrophase
