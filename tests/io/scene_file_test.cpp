// The scene parser: the default scene, overrides, and every kind of bad input, each message
// naming the file, the line, the key and what is allowed.

#include "io/scene_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace gyrophase {
namespace {

TEST(SceneFile, DefaultSceneParses) {
  const Scene s = LoadScene(std::nullopt);
  EXPECT_EQ(s.name, "default");
  EXPECT_EQ(s.rotor.inertia, Eigen::Vector3d(1.0, 1.05, 1.1));
  EXPECT_DOUBLE_EQ(s.rotor.mean_inertia, (1.0 + 1.05 + 1.1) / 3.0);
  EXPECT_NEAR(s.rotor.unbalance_direction.norm(), 1.0, 1e-15);
  EXPECT_EQ(s.spin.omega, 50.0);
  EXPECT_DOUBLE_EQ(s.spin.rho, M_PI / 3);
  ASSERT_TRUE(s.suspension[2].regulator.filter.has_value());
  EXPECT_EQ(s.suspension[2].regulator.filter->T4, 0.02);
  EXPECT_EQ(s.portrait.kinetic_moment, 10.0);
}

TEST(SceneFile, ShippedDefaultIsTheEmbeddedOne) {
  const Scene shipped =
      LoadScene(std::string(GYROPHASE_SOURCE_DIR) + "/assets/scenes/default.toml");
  EXPECT_EQ(shipped.rotor.unbalance_direction, LoadScene(std::nullopt).rotor.unbalance_direction);
}

TEST(SceneFile, PerAxisOverridesAndAngles) {
  const Scene s = ParseScene(R"(
[rotor]
inertia = [2, 2.1, 2.2]
unbalance_angles_deg = [90, 90]
[spin]
omega = "stationary"
omega_near = 40
[suspension]
regulator = "astatic"
T3 = 7
[suspension.z]
regulator = "passive"
[suspension.x.filter]
T4 = 0.01
)",
                             "t.toml");
  EXPECT_NEAR(s.rotor.unbalance_direction.y(), 1.0, 1e-15);
  EXPECT_NEAR(s.rotor.unbalance_direction.x(), 0.0, 1e-15);
  EXPECT_FALSE(s.spin.omega.has_value());
  EXPECT_EQ(s.spin.omega_near, 40.0);
  EXPECT_EQ(s.suspension[0].regulator.kind, RegulatorKind::kAstatic);
  EXPECT_EQ(s.suspension[0].regulator.T3, 7.0);
  EXPECT_EQ(s.suspension[2].regulator.kind, RegulatorKind::kPassive);
  ASSERT_TRUE(s.suspension[0].regulator.filter);
  EXPECT_EQ(s.suspension[0].regulator.filter->T4, 0.01);
  EXPECT_FALSE(s.suspension[1].regulator.filter);
}

struct BadScene {
  const char* what;
  const char* text;
  std::vector<std::string> expected;  // fragments the message must contain
};

class BadSceneTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, MessageNamesFileLineKeyAndAllowed) {
  const BadScene& c = GetParam();
  try {
    ParseScene(c.text, "bad.toml");
    FAIL() << c.what << ": no error";
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("bad.toml:", 0), 0u) << msg;
    EXPECT_NE(msg.find("allowed"), std::string::npos) << msg;
    for (const auto& f : c.expected)
      EXPECT_NE(msg.find(f), std::string::npos) << c.what << ": " << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, BadSceneTest,
    ::testing::Values(
        BadScene{"syntax", "[rotor]\nmass = = 1\n", {"bad.toml:2:", "syntax"}},
        BadScene{
            "unknown key", "[rotor]\nmas = 1\n", {"bad.toml:2:", "mas", "did you mean 'mass'"}},
        BadScene{"unknown table", "[rotr]\n", {"bad.toml:1:", "rotr", "did you mean 'rotor'"}},
        BadScene{"wrong type",
                 "[rotor]\nmass = \"heavy\"\n",
                 {"bad.toml:2:", "mass", "expected a number"}},
        BadScene{"non-positive moment",
                 "[rotor]\ninertia = [1, 0, 1]\n",
                 {"bad.toml:2:", "inertia", "non-positive"}},
        BadScene{"triangle inequality",
                 "\n[rotor]\ninertia = [1.0, 1.0, 3.0]\n",
                 {"bad.toml:3:", "inertia = [1.0, 1.0, 3.0]", "A + B >= C"}},
        BadScene{"eps out of range",
                 "[suspension]\neps = 1.5\n",
                 {"bad.toml:2:", "eps = 1.5", "(0, 1)"}},
        BadScene{
            "eps per axis", "[suspension.y]\neps = 0\n", {"bad.toml:2:", "[suspension.y] eps"}},
        BadScene{"zero direction",
                 "[rotor]\nunbalance_direction = [0, 0, 0]\n",
                 {"bad.toml:2:", "unbalance_direction", "zero vector"}},
        BadScene{
            "zero n", "[spin]\nn = [0, 0, 0]\n", {"bad.toml:2:", "n = [0, 0, 0]", "zero vector"}},
        BadScene{"negative stiffness",
                 "[suspension]\nk0 = -1\n",
                 {"bad.toml:2:", "k0 = -1", "[1e-06, 1e+09]"}},
        BadScene{"negative kappa", "[suspension.z]\nkappa = -3\n", {"bad.toml:2:", "kappa"}},
        BadScene{
            "improper rational",
            "[suspension]\nregulator = \"rational\"\nnumerator = [1, 2, 3]\ndenominator = [1, 1]\n",
            {"bad.toml:4:", "denominator", "degree"}},
        BadScene{"unknown regulator",
                 "[suspension]\nregulator = \"pid\"\n",
                 {"bad.toml:2:", "regulator", "astatic"}},
        BadScene{
            "omega word", "[spin]\nomega = \"fast\"\n", {"bad.toml:2:", "omega", "stationary"}},
        BadScene{"omega negative", "[spin]\nomega = -5\n", {"bad.toml:2:", "omega = -5"}},
        BadScene{"rho range", "[spin]\nrho_deg = 200\n", {"bad.toml:2:", "rho_deg", "[0, 180]"}},
        BadScene{"nan", "[rotor]\nmass = nan\n", {"bad.toml:2:", "mass"}},
        BadScene{"infinite element",
                 "[rotor]\ninertia = [1, inf, 1]\n",
                 {"bad.toml:2:", "inertia", "finite"}},
        BadScene{"vector size",
                 "[rotor]\nunbalance_direction = [1, 0]\n",
                 {"bad.toml:2:", "2 elements"}},
        BadScene{
            "filter Q", "[suspension.filter]\nQ = 0\n", {"bad.toml:2:", "[suspension.filter] Q"}},
        BadScene{"both directions",
                 "[rotor]\nunbalance_direction = [1, 0, 0]\nunbalance_angles_deg = [0, 0]\n",
                 {"bad.toml:3:", "unbalance_angles_deg", "one of the two"}},
        BadScene{
            "portrait L", "[portrait]\nkinetic_moment = 0\n", {"bad.toml:2:", "kinetic_moment"}},
        BadScene{"top-level value", "mass = 1\n", {"bad.toml:1:", "mass", "outside any table"}}));

TEST(SceneFile, MissingFileIsAnInputError) {
  EXPECT_THROW(LoadScene(std::string("/nonexistent/scene.toml")), SceneError);
}

}  // namespace
}  // namespace gyrophase

namespace gyrophase {
namespace {

TEST(SceneFile, EveryShippedSceneParses) {
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(GYROPHASE_SOURCE_DIR) + "/assets/scenes")) {
    if (entry.path().extension() != ".toml") continue;
    EXPECT_NO_THROW(LoadScene(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 5);
}

}  // namespace
}  // namespace gyrophase
