// The validity guards end to end (docs/model.md §6, README "Exit status"): an unstable axis is
// named with its margin at the start of the report and in the JSON, its stationary speeds are
// "invalid", simulate, animate and validate refuse it (exit 2) unless --allow-invalid, --strict turns every
// warning into exit status 3 after the outputs; the shipped scenes' suspensions all hold.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../model/routh_hurwitz.h"
#include "cli_test.h"

namespace gyrophase {
namespace {
namespace fs = std::filesystem;
using testing::RunGyrophase;

// The reproduction: κ = 100 and an aggressive lead τ = 2 s on axis ξ1 (x) only; the
// other axes keep the default static regulator (κ = 100, τ = 0.2 s, T = 0.05 s, ε = 0.05).
constexpr const char* kUnstableScene =
    "[suspension.x]\nkappa = 100.0\ntau = 2.0\n[spin]\nn = [0.6, 0.3, 0.74]\n";

class ValidityCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gyrophase_validity_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "unstable.toml") << kUnstableScene;
  }
  void TearDown() override { fs::remove_all(dir_); }
  testing::RunResult Run(const std::string& args) { return RunGyrophase(args, dir_.string()); }
  std::string Read(const std::string& name) {
    std::ifstream in(dir_ / name);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  nlohmann::json Json(const std::string& name) { return nlohmann::json::parse(Read(name)); }
  fs::path dir_;
};

// The scene's axis x is unstable by Routh–Hurwitz on its characteristic polynomial written out
// by hand, (1 + T0²p²)(1 + ετp)(1 + Tp) + κ(1 + τp) with T0 = 1 s; axes y, z are stable.
TEST_F(ValidityCli, TheReproductionSceneIsUnstableOnXByRouthHurwitz) {
  auto characteristic = [](double kappa, double tau) {
    const double eps = 0.05, T = 0.05;
    return std::vector<double>{1 + kappa, eps * tau + T + kappa * tau, eps * tau * T + 1,
                               eps * tau + T, eps * tau * T};
  };
  EXPECT_FALSE(testing::RouthHurwitzStable(characteristic(100.0, 2.0)));
  EXPECT_TRUE(testing::RouthHurwitzStable(characteristic(100.0, 0.2)));
}

TEST_F(ValidityCli, SpinupReportStartsWithTheWarningAndJsonSaysInvalid) {
  const auto r = Run("spinup unstable.toml --json out.json");
  ASSERT_EQ(r.status, 0) << r.output;  // warnings alone do not fail without --strict
  EXPECT_NE(r.output.find("gyrophase: warning: axis x of the suspension is unstable"),
            std::string::npos)
      << r.output;
  Run("spinup unstable.toml 2> stderr.txt | cat > report.txt");  // stdout alone
  const std::string report = Read("report.txt");
  EXPECT_EQ(
      report.rfind("WARNING: axis x of the suspension is unstable (closed-loop margin 7.775", 0),
      0u)
      << report;
  EXPECT_NE(report.find("does not hold the rotor"), std::string::npos);
  EXPECT_NE(report.find("invalid (the suspension does not hold the rotor)"), std::string::npos);
  EXPECT_EQ(report.find("rad/s  stable"), std::string::npos) << report;
  const auto j = Json("out.json");
  const auto& v = j["validity"];
  EXPECT_FALSE(v["valid"].get<bool>());
  EXPECT_FALSE(v["suspension_holds"].get<bool>());
  EXPECT_FALSE(v["suspension_stable"]["x"].get<bool>());
  EXPECT_TRUE(v["suspension_stable"]["y"].get<bool>());
  EXPECT_TRUE(v["suspension_stable"]["z"].get<bool>());
  EXPECT_EQ(v["verdicts"]["x"], "unstable");
  EXPECT_NEAR(v["margins"]["x"].get<double>(), 7.77547, 1e-5);
  EXPECT_EQ(v["margins"]["x"], j["closed_loop"]["x"]["margin"]);
  EXPECT_LT(v["margins"]["y"].get<double>(), 0.0);
  ASSERT_FALSE(j["stationary_speeds"].empty());
  for (const auto& speed : j["stationary_speeds"]) {
    EXPECT_EQ(speed["regime"], "invalid");
    EXPECT_FALSE(speed.contains("stable"));
    EXPECT_FALSE(speed.contains("stability"));
  }
  for (const char* check : {"inertia_splitting", "nutation_rate", "precession_rate", "spin_up_rate",
                            "suspension_bandwidth"}) {
    ASSERT_TRUE(v["averaging"].contains(check)) << check;
    EXPECT_EQ(v["averaging"][check]["bound"].get<double>(), 0.1) << check;
    EXPECT_EQ(v["averaging"][check]["ok"].get<bool>(),
              v["averaging"][check]["value"].get<double>() <= 0.1)
        << check;
  }
}

TEST_F(ValidityCli, SimulateAndAnimateRefuseUnlessAllowInvalid) {
  auto r = Run("simulate unstable.toml --t-end 1 --csv out.csv");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--allow-invalid"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("axis x"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out.csv"));
  r = Run("animate unstable.toml -o out.gif");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--allow-invalid"), std::string::npos) << r.output;
  r = Run("animate unstable.toml --view spinup -o out.gif");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out.gif"));
  // validate too: its un-averaged rotor would run away until the step budget is spent.
  r = Run("validate unstable.toml --t-end 1");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--allow-invalid"), std::string::npos) << r.output;
  r = Run("simulate unstable.toml --t-end 1 --csv out.csv --json out.json --allow-invalid");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out.csv"));
  EXPECT_FALSE(Json("out.json")["validity"]["suspension_holds"].get<bool>());
  r = Run("animate unstable.toml --allow-invalid --still 0 --width 64 -o still.png");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "still.png"));
}

// --strict: exit status 3, after every output has been written.
TEST_F(ValidityCli, StrictTurnsWarningsIntoStatusThreeAfterTheOutputs) {
  auto r = Run("spinup unstable.toml --strict --json out.json");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_FALSE(Json("out.json")["validity"]["valid"].get<bool>());
  r = Run("simulate unstable.toml --t-end 1 --csv out.csv --allow-invalid --strict");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out.csv"));
  r = Run("portrait unstable.toml --json p.json --strict");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_FALSE(Json("p.json")["validity"]["suspension_holds"].get<bool>());
  // Refusal comes first: without --allow-invalid it is still exit 2.
  EXPECT_EQ(Run("simulate unstable.toml --t-end 1 --strict").status, 2);
  // A scene with nothing to warn about passes --strict.
  r = Run("spinup '" GYROPHASE_SOURCE_DIR "/assets/scenes/static_regulator.toml' --strict");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
}

// Every shipped scene's suspension holds the rotor (no axis unstable or marginal). The
// averaging checks pass on four of them; on the other four the suspension-bandwidth check
// warns (docs/model.md §6): the selective filter of default.toml and filter_stationary.toml
// (width 1/(Q T4) = 5 rad/s at Ω = 50 rad/s against a nutation bound ν ≈ 4.8 rad/s), the slow
// spin of astatic_regulator.toml (Ω = 1.03 rad/s, lightly damped poles at 0.2 1/s) and the
// τ = 0.3 s axis of anisotropic.toml. The test records that finding rather than hiding it.
TEST_F(ValidityCli, ShippedScenesHoldTheRotor) {
  const std::map<std::string, double> bandwidth_warns = {{"default.toml", 1.419},
                                                         {"filter_stationary.toml", 1.420},
                                                         {"astatic_regulator.toml", 0.405},
                                                         {"anisotropic.toml", 0.111}};
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(GYROPHASE_SOURCE_DIR "/assets/scenes")) {
    const std::string name = entry.path().filename().string();
    ++scenes;
    const auto r = Run("spinup '" + entry.path().string() + "' --json s.json");
    ASSERT_EQ(r.status, 0) << name << ": " << r.output;
    const auto v = Json("s.json")["validity"];
    EXPECT_TRUE(v["suspension_holds"].get<bool>()) << name;
    for (const char* axis : {"x", "y", "z"})
      EXPECT_TRUE(v["suspension_stable"][axis].get<bool>()) << name << " " << axis;
    for (const auto& [check, result] : v["averaging"].items()) {
      const bool expected_ok = check != "suspension_bandwidth" || !bandwidth_warns.contains(name);
      EXPECT_EQ(result["ok"].get<bool>(), expected_ok)
          << name << " " << check << " = " << result["value"];
    }
    if (auto found = bandwidth_warns.find(name); found != bandwidth_warns.end()) {
      EXPECT_NEAR(v["averaging"]["suspension_bandwidth"]["value"].get<double>(), found->second,
                  1e-3)
          << name;
      EXPECT_NE(r.output.find("gyrophase: warning: averaging check suspension_bandwidth"),
                std::string::npos)
          << name;
    } else {
      EXPECT_TRUE(v["valid"].get<bool>()) << name;
      EXPECT_EQ(r.output.find("warning"), std::string::npos) << name << ": " << r.output;
    }
  }
  EXPECT_EQ(scenes, 8);
  // The main job: the default portrait states its suspension term, so only the rotor's checks
  // apply, and they pass.
  const auto r = Run("portrait --json p.json");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  const auto v = Json("p.json")["validity"];
  EXPECT_FALSE(v["suspension_used"].get<bool>());
  EXPECT_TRUE(v["valid"].get<bool>());
}

}  // namespace
}  // namespace gyrophase
