// `gyrophase drift` end to end: the default scene (its [portrait] regime), a scene at its
// stationary speed, an equilibrium start, and the refusals (exit 2) with their reasons.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_test.h"

namespace gyrophase {
namespace {
namespace fs = std::filesystem;
using testing::RunGyrophase;

const std::string kScenes = GYROPHASE_SOURCE_DIR "/assets/scenes/";

nlohmann::json JsonOf(const std::string& args) {
  const auto r = RunGyrophase(args + " --json -");
  EXPECT_EQ(r.status, 0) << r.output;
  return r.status == 0 ? nlohmann::json::parse(r.output) : nlohmann::json();
}

// The default scene states its regime by [portrait] (L = 10, Mge = 2): σ(t_end) is the mean
// rate −(Mge/L)⟨h⟩ times t_end plus the periodic part at the phase (σ0 = 0).
TEST(DriftCli, DefaultSceneUsesThePortraitCoefficients) {
  const auto j = JsonOf("drift --t-end 1000");
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["kind"], "orbit");
  EXPECT_EQ(j["orbit"]["class"], "seam");
  EXPECT_TRUE(j["regime"]["omega"].is_null());
  EXPECT_EQ(j["regime"]["portrait_overrides"].size(), 3u);
  const double rate = j["mean_sigma_rate"].get<double>();
  EXPECT_NEAR(rate, -0.2 * j["orbit"]["mean_h"].get<double>(), 1e-15);
  const auto& p = j["prediction"];
  EXPECT_NEAR(p["sigma"].get<double>(), rate * 1000.0 + p["periodic"].get<double>(), 1e-12);
  EXPECT_GE(p["periodic"].get<double>(), j["periodic"]["min"].get<double>());
  EXPECT_LE(p["periodic"].get<double>(), j["periodic"]["max"].get<double>());
  EXPECT_LT(p["phase"].get<double>(), j["period"].get<double>());
  // The same orbit as `gyrophase orbit` from the same point.
  const auto orbit = JsonOf("orbit --from 0.6,0.3,0.74");
  EXPECT_EQ(orbit["period"], j["period"]);
  EXPECT_EQ(orbit["mean_sigma_rate"], j["mean_sigma_rate"]);
}

TEST(DriftCli, StationarySceneReportsItsSpeed) {
  const auto r = RunGyrophase("drift '" + kScenes + "filter_stationary.toml' --t-end 33678");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("stationary speed Omega = 50.138"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("from the scene's rotor and suspension"), std::string::npos);
  EXPECT_NE(r.output.find("sigma(t_end = 33678 s)"), std::string::npos) << r.output;
}

// n = y is an exact equilibrium of the middle-axis scene (d = y): σ drifts at −(Mge/L)·1.
TEST(DriftCli, EquilibriumStart) {
  const auto j = JsonOf("drift '" + kScenes + "middle_axis.toml' --from 0,1,0 --t-end 100");
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["kind"], "equilibrium");
  EXPECT_TRUE(j["period"].is_null());
  EXPECT_TRUE(j["orbit"].is_null());
  EXPECT_DOUBLE_EQ(j["mean_sigma_rate"].get<double>(), -0.2);
  EXPECT_DOUBLE_EQ(j["prediction"]["sigma"].get<double>(), -20.0);
  EXPECT_EQ(j["periodic"]["peak_to_peak"].get<double>(), 0.0);
}

TEST(DriftCli, RefusalsExitTwoWithTheReason) {
  auto r = RunGyrophase("drift '" + kScenes + "anisotropic.toml' --from 1,0,0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("anisotropic"), std::string::npos) << r.output;
  r = RunGyrophase("drift '" + kScenes + "middle_axis.toml'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--from"), std::string::npos) << r.output;
  r = RunGyrophase("drift --t-end -1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--t-end"), std::string::npos) << r.output;
  r = RunGyrophase("drift --from 0,0,0");
  EXPECT_EQ(r.status, 2) << r.output;

  // A numeric omega that is no stationary speed, with coefficients that need it.
  const fs::path dir = fs::temp_directory_path() / "gyrophase_drift_cli";
  fs::create_directories(dir);
  std::ofstream(dir / "s.toml") << "[suspension.filter]\nQ = 10.0\nT4 = 0.02\nn0 = 0.1\n"
                                   "[spin]\nomega = 50.0\nn = [0.6, 0.3, 0.74]\n";
  r = RunGyrophase("drift '" + (dir / "s.toml").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("s.toml:6:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not a stable stationary speed"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gyrophase
