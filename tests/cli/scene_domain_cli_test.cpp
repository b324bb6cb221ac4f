// The scene keys' domains end to end (README.md "Scene files", io/scene_domain.h): a value just
// inside a key's bound works for spinup and portrait (exit 0, no undocumented null in the
// JSON); one just outside is exit 2 at parse time, naming FILE:LINE:COLUMN, the key and the
// value. Also: integers that are not exactly doubles, directions of any magnitude, and a
// missing render backend (exit 2 with the Debian package).

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_test.h"

namespace gyrophase {
namespace {
namespace fs = std::filesystem;
using testing::RunGyrophase;

// One key's bounds: the scene "[table]\nkey = VALUE\n" + extra with VALUE just inside (lower,
// upper) and just outside (below, above; nullptr where there is no outside, e.g. 0 with the
// rest of the domain positive). `extra` holds keys the bound needs (e.g. a smaller unbalance
// for a tiny rotor).
struct KeyBound {
  const char* table;
  const char* key;
  const char* lower;
  const char* upper;
  const char* below;
  const char* above;
  const char* extra = "";
};

std::string Scene(const KeyBound& b, const std::string& value) {
  return "[" + std::string(b.table) + "]\n" + b.key + " = " + value + "\n" + b.extra;
}

// The JSON holds no null but the documented ones (bands[].to, stationary_speeds[].slope at an
// undamped resonance, separatrices[].to, families[].lower/upper).
void ExpectNoUndocumentedNull(const nlohmann::json& j, const std::string& where) {
  if (j.is_null()) {
    ADD_FAILURE() << "null at " << where;
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (value.is_null() && (key == "to" || key == "lower" || key == "upper" || key == "slope"))
        continue;
      ExpectNoUndocumentedNull(value, where + "." + key);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      ExpectNoUndocumentedNull(j[i], where + "[" + std::to_string(i) + "]");
  }
}

class SceneDomainFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (char& c : name)
      if (c == '/') c = '_';
    dir_ = fs::temp_directory_path() / ("gyrophase_domain_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& text) {
    std::ofstream(dir_ / "d.toml") << text;
    return (dir_ / "d.toml").string();
  }
  fs::path dir_;
};

class SceneDomainCli : public SceneDomainFiles, public ::testing::WithParamInterface<KeyBound> {
 protected:
  void ExpectWorks(const std::string& value) {
    const std::string scene = Write(Scene(GetParam(), value));
    for (const char* command : {"spinup", "portrait"}) {
      const auto r =
          RunGyrophase(std::string(command) + " '" + scene + "' --json out.json", dir_.string());
      ASSERT_EQ(r.status, 0) << command << " with " << GetParam().key << " = " << value << ":\n"
                             << r.output;
      std::ifstream in(dir_ / "out.json");
      ExpectNoUndocumentedNull(nlohmann::json::parse(in),
                               std::string(command) + " " + GetParam().key + " = " + value);
    }
  }
  void ExpectRejected(const std::string& value) {
    const KeyBound& b = GetParam();
    fs::remove(dir_ / "out.json");  // from the runs inside the domain
    const std::string scene = Write(Scene(b, value));
    const std::string position = "d.toml:2:" + std::to_string(std::string(b.key).size() + 4) + ":";
    const std::string key = "[" + std::string(b.table) + "] " + b.key + " = ";
    for (const char* command : {"spinup", "portrait"}) {
      const auto r =
          RunGyrophase(std::string(command) + " '" + scene + "' --json out.json", dir_.string());
      EXPECT_EQ(r.status, 2) << command << " with " << b.key << " = " << value << ":\n" << r.output;
      EXPECT_NE(r.output.find(position + " " + key), std::string::npos) << r.output;
      EXPECT_NE(r.output.find("allowed: "), std::string::npos) << r.output;
      EXPECT_FALSE(fs::exists(dir_ / "out.json"));
    }
  }
};

TEST_P(SceneDomainCli, InsideWorksOutsideIsExitTwoAtTheKey) {
  const KeyBound& b = GetParam();
  ExpectWorks(b.lower);
  ExpectWorks(b.upper);
  if (b.below) ExpectRejected(b.below);
  if (b.above) ExpectRejected(b.above);
}

INSTANTIATE_TEST_SUITE_P(
    EveryKey, SceneDomainCli,
    ::testing::Values(
        KeyBound{"rotor", "inertia", "[1e-9, 1.05e-9, 1.1e-9]", "[0.9e4, 0.95e4, 1e4]",
                 "[0.99e-9, 1e-9, 1e-9]", "[1e4, 1e4, 1.01e4]", "unbalance = 1e-6\n"},
        KeyBound{"rotor", "mean_inertia", "1e-9", "1e4", "0.99e-9", "1.01e4", "unbalance = 1e-6\n"},
        KeyBound{"rotor", "mass", "1e-6", "1e4", "0.99e-6", "1.01e4"},
        KeyBound{"rotor", "unbalance", "0", "1.0246950765959597", "-1e-300", "1.025"},
        KeyBound{"rotor", "gravity", "0", "1e3", "-1e-300", "1.01e3"},
        KeyBound{"rotor", "unbalance_angles_deg", "[-360, -360]", "[360, 360]", "[-360.1, 0]",
                 "[0, 360.1]"},
        KeyBound{"spin", "omega", "1e-3", "1e6", "0.99e-3", "1.01e6"},
        KeyBound{"spin", "sigma_deg", "-360", "360", "-360.1", "360.1"},
        KeyBound{"spin", "rho_deg", "0", "180", "-1e-300", "180.1"},
        KeyBound{"suspension", "k0", "1e-6", "1e9", "0.99e-6", "1.01e9"},
        KeyBound{"suspension", "kappa", "0", "1e6", "-1e-300", "1.01e6"},
        KeyBound{"suspension", "gain", "1e-3", "1e3", "0.99e-3", "1.01e3"},
        KeyBound{"suspension", "tau", "1e-6", "1e3", "0.99e-6", "1.01e3"},
        KeyBound{"suspension", "T", "1e-6", "1e3", "0.99e-6", "1.01e3"},
        KeyBound{"suspension", "T1", "1e-6", "1e3", "0.99e-6", "1.01e3"},
        KeyBound{"suspension", "eps", "1e-4", "0.999", "0.99e-4", "0.9991"},
        KeyBound{"suspension", "T3", "1e-3", "1e4", "0.99e-3", "1.01e4",
                 "regulator = \"astatic\"\n"},
        KeyBound{"suspension", "numerator", "[1e6, -1e6]", "[-1e6]", "[1.01e6]", "[0, -1.01e6]",
                 "regulator = \"rational\"\ndenominator = [1e-6, 1e6, 1e6]\n"},
        KeyBound{"suspension.filter", "Q", "1e-2", "1e4", "0.99e-2", "1.01e4"},
        KeyBound{"suspension.filter", "T4", "1e-6", "1e3", "0.99e-6", "1.01e3"},
        KeyBound{"suspension.filter", "n0", "0", "1e6", "-1e-300", "1.01e6"},
        KeyBound{"suspension.y", "kappa", "0", "1e6", "-1e-300", "1.01e6"},
        KeyBound{"portrait", "kinetic_moment", "1e-6", "1e7", "0.99e-6", "1.01e7",
                 "gravity_moment = 5e-4\nsuspension_term = 1e-13\n"},
        KeyBound{"portrait", "gravity_moment", "-1e9", "1e9", "-1.01e9", "1.01e9"},
        KeyBound{"portrait", "suspension_term", "-1e8", "1e8", "-1.01e8", "1.01e8"}));

using SceneDomainCliOnce = SceneDomainFiles;

// Directions of any finite magnitude are normalised the same way for every command.
TEST_F(SceneDomainCliOnce, DirectionsOfAnyMagnitude) {
  for (const char* d : {"[1e300, 1e300, 0]", "[1e-300, 1e-300, 0]", "[-1.7e308, 1, 5e-324]"}) {
    const std::string scene =
        Write(std::string("[rotor]\nunbalance_direction = ") + d + "\n[spin]\nn = " + d + "\n");
    for (const char* command : {"spinup", "portrait"})
      EXPECT_EQ(RunGyrophase(std::string(command) + " '" + scene + "' --json -").status, 0)
          << command << " d = " << d;
  }
}

// An integer that is not exactly a double is exit 2 at its position; one that overflows
// int64 is a TOML error at its position.
TEST_F(SceneDomainCliOnce, BigIntegersAreExitTwoAtTheKey) {
  for (const char* value : {"9007199254740993", "-9007199254740993"}) {
    const auto r = RunGyrophase("spinup '" + Write(std::string("[rotor]\nmass = ") + value + "\n") +
                                "' --json -");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("d.toml:2:8: [rotor] mass = "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("2^53"), std::string::npos) << r.output;
  }
  const auto big = RunGyrophase(
      "spinup '" + Write("[rotor]\ninertia = [1, 1, 9007199254740993]\n") + "' --json -");
  EXPECT_EQ(big.status, 2) << big.output;
  EXPECT_NE(big.output.find("d.toml:2:11: [rotor] inertia"), std::string::npos) << big.output;
  const auto overflow =
      RunGyrophase("spinup '" + Write("[rotor]\nmass = 99999999999999999999\n") + "' --json -");
  EXPECT_EQ(overflow.status, 2) << overflow.output;
  EXPECT_NE(overflow.output.find("d.toml:2:"), std::string::npos) << overflow.output;
  // 2^53 itself is exact: the key's domain decides.
  const auto exact =
      RunGyrophase("spinup '" + Write("[rotor]\nmass = 9007199254740992\n") + "' --json -");
  EXPECT_EQ(exact.status, 2) << exact.output;
  EXPECT_NE(exact.output.find("d.toml:2:8: [rotor] mass = 9007199254740992: out of range"),
            std::string::npos)
      << exact.output;
}

// A machine without libOSMesa and libEGL: exit 2 naming the Debian packages, not an internal
// error.
TEST_F(SceneDomainCliOnce, MissingRenderBackendIsExitTwoWithThePackage) {
  ::setenv("GYROPHASE_UNAVAILABLE_GL_LIBRARIES", "1", 1);
  const auto r = RunGyrophase("portrait -o out.png", dir_.string());
  ::unsetenv("GYROPHASE_UNAVAILABLE_GL_LIBRARIES");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("install the Debian package libosmesa6"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("install the Debian package libegl1"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out.png"));
}

}  // namespace
}  // namespace gyrophase
