// Scene values set over a scene file (--set KEY=VALUE, io/scene_file.h): they change the scene
// exactly as editing the file would, every check of the parser applies to them, and their
// messages read "(from --set)" where a file's read FILE:LINE:COLUMN.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/scene_file.h"

namespace gyrophase {
namespace {

const char* kScene = R"([rotor]
mass = 1.0
[suspension]
kappa = 100
[suspension.filter]
T4 = 0.02
)";

// The message of the SceneError of parsing kScene with `overrides` ("" if none).
std::string ErrorOf(const std::vector<std::string>& overrides) {
  try {
    ParseScene(kScene, "s.toml", overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneOverrides, ChangeTheSceneAsEditingTheFileWould) {
  const Scene set = ParseScene(
      kScene, "s.toml",
      std::vector<std::string>{"suspension.filter.T4=0.021", "suspension.x.kappa=80",
                               "rotor.unbalance_direction=[0,1,0.1]", "spin.omega=\"stationary\""});
  const Scene edited = ParseScene(R"([rotor]
mass = 1.0
unbalance_direction = [0, 1, 0.1]
[spin]
omega = "stationary"
[suspension]
kappa = 100
[suspension.filter]
T4 = 0.021
[suspension.x]
kappa = 80
)",
                                  "s.toml");
  for (std::size_t axis = 0; axis < 3; ++axis) {
    EXPECT_EQ(set.suspension[axis].kappa, edited.suspension[axis].kappa) << axis;
    EXPECT_EQ(set.suspension[axis].regulator.filter->T4, 0.021) << axis;
  }
  EXPECT_EQ(set.suspension[0].kappa, 80.0);
  EXPECT_EQ(set.suspension[1].kappa, 100.0);
  EXPECT_EQ(set.rotor.unbalance_direction, edited.rotor.unbalance_direction);
  EXPECT_FALSE(set.spin.omega.has_value());
  EXPECT_EQ(set.Where("[suspension.x] kappa"), "(from --set)");
  EXPECT_EQ(set.Where("[rotor] mass"), "s.toml:2:8");
}

TEST(SceneOverrides, NameTheSceneAndAreRecordedInOrder) {
  const std::vector<std::string> overrides = {"rotor.mass=2", "suspension.kappa=50"};
  const Scene s = ParseScene(kScene, "dir/s.toml", overrides);
  EXPECT_EQ(s.name, "s.toml with --set rotor.mass=2 --set suspension.kappa=50");
  EXPECT_EQ(s.source, "dir/s.toml");
  EXPECT_EQ(s.overrides, overrides);
  EXPECT_EQ(s.sha256, ParseScene(kScene, "dir/s.toml").sha256);  // of the file's bytes
  EXPECT_EQ(LoadScene(std::nullopt, overrides).name,
            "default with --set rotor.mass=2 --set suspension.kappa=50");
}

TEST(SceneOverrides, EveryCheckAppliesWithFromSetInPlaceOfThePosition) {
  EXPECT_EQ(ErrorOf({"suspension.filter.T4=5000"}),
            "(from --set): [suspension.filter] T4 = 5000: out of range; allowed: a number in "
            "[1e-06, 1000] s (a filter tuned between 1e-3 and 1e6 rad/s)");
  EXPECT_EQ(ErrorOf({"rotor.mas=2"}),
            "(from --set): [rotor] mas = 2: unknown key (did you mean 'mass'?); allowed: "
            "inertia, mean_inertia, mass, unbalance, unbalance_direction, unbalance_angles_deg, "
            "gravity");
  EXPECT_EQ(
      ErrorOf({"suspension.x.kapa=80"})
          .rfind("(from --set): [suspension.x] kapa = 80: unknown key (did you mean 'kappa'?)", 0),
      0u);
  EXPECT_EQ(ErrorOf({"rotr.mass=2"})
                .rfind("(from --set): rotr = (a table): unknown key (did you mean 'rotor'?)", 0),
            0u);
  EXPECT_EQ(ErrorOf({"spin.omega=\"fast\""})
                .rfind("(from --set): [spin] omega = \"fast\": unknown word", 0),
            0u);
  EXPECT_EQ(ErrorOf({"rotor.unbalance_direction=[0,0,0]"})
                .rfind("(from --set): [rotor] unbalance_direction = [0, 0, 0]: a zero vector", 0),
            0u);
  EXPECT_EQ(ErrorOf({"rotor.mass=\"heavy\""})
                .rfind("(from --set): [rotor] mass = \"heavy\": expected a number", 0),
            0u);
  // A check across keys names the key the override set.
  EXPECT_EQ(ErrorOf({"rotor.unbalance=100"}).rfind("(from --set): [rotor] unbalance = 100: ", 0),
            0u);
  EXPECT_EQ(ErrorOf({"rotor.mass=1e9"}).rfind("(from --set): [rotor] mass = 1000000000.0", 0), 0u);
  // The file's own errors keep their positions.
  try {
    ParseScene("[rotor]\nmass = -1\n", "s.toml", std::vector<std::string>{"rotor.gravity=1"});
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("s.toml:2:8: [rotor] mass = -1: out of range", 0), 0u)
        << e.what();
  }
}

TEST(SceneOverrides, MalformedOnesAreSceneErrorsNamingTheArgument) {
  EXPECT_EQ(ErrorOf({"suspension.kappa"}).rfind("--set suspension.kappa: no '='", 0), 0u);
  EXPECT_EQ(
      ErrorOf({"rotor.mass=2kg"}).rfind("--set rotor.mass=2kg: '2kg' is not one TOML value", 0),
      0u);
  EXPECT_EQ(ErrorOf({"rotor.mass.value=2"})
                .rfind("--set rotor.mass.value=2: rotor.mass is 1.0, not a table", 0),
            0u);
}

}  // namespace
}  // namespace gyrophase
