#include "cli_test.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace gyrophase {
namespace {
namespace fs = std::filesystem;
using testing::RunGyrophase;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gyrophase_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

TEST_F(Cli, HelpAndVersionFollowConventions) {
  auto r = RunGyrophase("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("spinup"), std::string::npos);
  r = RunGyrophase("spinup --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("--json"), std::string::npos);
  r = RunGyrophase("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output.rfind("gyrophase ", 0), 0u);
  EXPECT_EQ(RunGyrophase("").status, 2);                // a subcommand is required
  EXPECT_EQ(RunGyrophase("frobnicate").status, 2);      // unknown subcommand
  EXPECT_EQ(RunGyrophase("spinup --jsn x").status, 2);  // unknown option
}

TEST_F(Cli, SpinupJsonOfTheDefaultScene) {
  const auto r = RunGyrophase("spinup --json out.json", dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir_ / "out.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["stationary_speeds"].size(), 3u);
  // The filter's stable speed, 1/T4 = 50 rad/s shifted by Δ of (2.14): between the two
  // unstable ones, and close to 50 (|Δ| ~ Q⁻² = 1 %).
  EXPECT_TRUE(j["stationary_speeds"][1]["stable"].get<bool>());
  EXPECT_NEAR(j["stationary_speeds"][1]["omega"].get<double>(), 50.0, 0.5);
  EXPECT_FALSE(j["stationary_speeds"][0]["stable"].get<bool>());
  for (const char* axis : {"x", "y", "z"}) {
    EXPECT_TRUE(j["closed_loop"][axis]["stable"].get<bool>());
    EXPECT_LT(j["closed_loop"][axis]["margin"].get<double>(), 0.0);
    EXPECT_EQ(j["closed_loop"][axis]["poles"].size(), 6u);
  }
  ASSERT_EQ(j["bands"].size(), 4u);
  EXPECT_EQ(j["bands"][1]["effect"], "spin-up");
  EXPECT_TRUE(j["bands"][3]["to"].is_null());
}

TEST_F(Cli, BadSceneExitsTwoNamingFileLineAndKeyAndWritesNothing) {
  const std::string scene = Write("bad.toml", "[rotor]\nmass = 1\n\n[suspension]\neps = 2\n");
  const auto r = RunGyrophase("spinup '" + scene + "' --json out.json", dir_.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("bad.toml:5:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("eps = 2"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out.json"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(Cli, UnwritableOutputExitsTwo) {
  const auto r = RunGyrophase("spinup --json /nonexistent/dir/out.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("/nonexistent/dir"), std::string::npos) << r.output;
}

TEST_F(Cli, MissingSceneFileExitsTwo) {
  const auto r = RunGyrophase("spinup /nonexistent.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("/nonexistent.toml"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace gyrophase
