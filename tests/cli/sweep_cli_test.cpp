// gyrophase sweep and sweep-merge end to end: shards run through GNU parallel (Debian's
// `parallel`, installed by scripts/setup.sh) and merged are byte-identical to the single run;
// resuming skips complete parts; the merge refuses missing, duplicated and foreign parts;
// bad requests exit 2 without output.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_test.h"

namespace gyrophase::testing {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gyrophase_sweep_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// A request with a grid, two quantities and refinement (boundary rows too).
const std::string kRequest =
    "'" GYROPHASE_SOURCE_DIR
    "/assets/scenes/static_regulator.toml' --vary suspension.tau=0.04:0.2:9 "
    "--vary 'suspension.kappa=[40, 80]' --compute speeds,closed_loop --refine speeds";

TEST_F(SweepCli, FourShardsThroughGnuParallelMergeToTheSingleRunByteForByte) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "GNU parallel is not installed (scripts/setup.sh installs it)";
  for (const char* ext : {"csv", "json"}) {
    const std::string single = (dir_ / (std::string("single.") + ext)).string();
    const std::string merged = (dir_ / (std::string("merged.") + ext)).string();
    RunResult r = RunGyrophase("sweep " + kRequest + " -o '" + single + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    r = RunGyrophase("sweep " + kRequest + " --emit parallel --shards 4 -o '" + merged + "' > '" +
                     (dir_ / "job.sh").string() + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string script = Slurp(dir_ / "job.sh");
    EXPECT_NE(script.find("parallel -q"), std::string::npos) << script;
    r = RunGyrophase("--version >/dev/null && bash '" + (dir_ / "job.sh").string() + "'");
    ASSERT_EQ(r.status, 0) << r.output << script;
    ASSERT_TRUE(fs::exists(merged)) << r.output;
    EXPECT_EQ(Slurp(merged), Slurp(single)) << ext;
    for (int k = 0; k < 4; ++k)
      EXPECT_TRUE(fs::exists(merged + ".parts/part-" + std::to_string(k) + "-of-4.json"));
    // Rerunning the script resumes: every shard is complete and skipped.
    r = RunGyrophase("--version >/dev/null && bash '" + (dir_ / "job.sh").string() + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("already complete"), std::string::npos) << r.output;
    EXPECT_EQ(Slurp(merged), Slurp(single));
  }
}

TEST_F(SweepCli, TheMergeRefusesMissingDuplicatedAndForeignParts) {
  const auto part = [&](int k, int n, const std::string& extra = "") {
    const std::string p =
        (dir_ / ("p" + std::to_string(k) + "of" + std::to_string(n) + extra + ".json")).string();
    const RunResult r = RunGyrophase("sweep " + kRequest + extra + " --shard " + std::to_string(k) +
                                     "/" + std::to_string(n) + " -o '" + p + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    return "'" + p + "'";
  };
  const std::string p0 = part(0, 3), p1 = part(1, 3), p2 = part(2, 3);
  const std::string out = "'" + (dir_ / "out.csv").string() + "'";
  RunResult r = RunGyrophase("sweep-merge " + p0 + " " + p2 + " -o " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("shard 1 of 3 is missing"), std::string::npos) << r.output;
  r = RunGyrophase("sweep-merge " + p0 + " " + p1 + " " + p1 + " " + p2 + " -o " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("again"), std::string::npos) << r.output;
  const std::string foreign = part(1, 3, " --set suspension.T=0.06");
  r = RunGyrophase("sweep-merge " + p0 + " " + foreign + " " + p2 + " -o " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("not of"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out.csv"));
  r = RunGyrophase("sweep-merge " + p2 + " " + p0 + " " + p1 + " -o " + out);
  EXPECT_EQ(r.status, 0) << r.output;
}

TEST_F(SweepCli, BadRequestsExitTwoWithoutOutput) {
  const std::string out = "'" + (dir_ / "t.csv").string() + "'";
  for (const std::string args :
       {"--vary suspension.tau=1:2 --compute speeds", "--vary suspension.tau=1:2:3 --compute speed",
        "--vary suspension.tau=1:2:3", "--vary suspension.nope=1:2:3 --compute speeds",
        "--vary suspension.tau=-1:1:3 --compute speeds",
        "--vary suspension.tau=1:2:3 --compute validate",
        "--vary suspension.tau=1:2:3 --compute speeds --shard 4/4",
        "--points missing.csv --compute speeds"}) {
    const RunResult r = RunGyrophase("sweep " + args + " -o " + out);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("allowed"), std::string::npos) << args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "t.csv")) << args;
  }
  const RunResult r = RunGyrophase("sweep --vary suspension.tau=1:2:3 --compute speeds -o " +
                                   (dir_ / "t.txt").string());
  EXPECT_EQ(r.status, 2) << r.output;
}

TEST_F(SweepCli, ASweepTableInTheSceneFileWithAPointList) {
  std::ofstream(dir_ / "points.csv") << "suspension.tau\n0.1\n0.2\n";
  std::ofstream scene(dir_ / "study.toml");
  scene << Slurp(GYROPHASE_SOURCE_DIR "/assets/scenes/static_regulator.toml")
        << "\n[sweep]\npoints = \"points.csv\"\ncompute = [\"speeds\"]\n";
  scene.close();
  RunResult r = RunGyrophase("sweep study.toml", dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("\n0,0.1,speeds,ok"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\n1,0.2,speeds,ok"), std::string::npos) << r.output;
  // The other commands ignore [sweep].
  r = RunGyrophase("spinup study.toml", dir_.string());
  EXPECT_EQ(r.status, 0) << r.output;
  // A points path out of the scene's tree is refused.
  std::ofstream escape(dir_ / "escape.toml");
  escape << "[sweep]\npoints = \"../../etc/passwd\"\ncompute = [\"speeds\"]\n";
  escape.close();
  r = RunGyrophase("sweep escape.toml", dir_.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("leaves"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace gyrophase::testing

namespace gyrophase::testing {
namespace {

TEST_F(SweepCli, PlotDrawsTheAtlasAndTheMergeDrawsTheSamePixels) {
  const std::string request =
      "'" GYROPHASE_SOURCE_DIR
      "/assets/scenes/filter_stationary.toml' --vary "
      "suspension.filter.T4=0.01:0.04:7 --vary suspension.filter.n0=0.05:0.5:4 --compute speeds "
      "--refine speeds";
  const std::string single = (dir_ / "single.png").string();
  RunResult r = RunGyrophase("sweep " + request + " -o '" + (dir_ / "s.csv").string() +
                             "' --plot '" + single + "' --dpi 100");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("Figure: "), std::string::npos) << r.output;
  std::string parts;
  for (int k = 0; k < 2; ++k) {
    const std::string p = (dir_ / ("p" + std::to_string(k) + ".json")).string();
    r = RunGyrophase("sweep " + request + " --shard " + std::to_string(k) + "/2 -o '" + p + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    parts += " '" + p + "'";
  }
  const std::string merged = (dir_ / "merged.png").string();
  r = RunGyrophase("sweep-merge" + parts + " -o '" + (dir_ / "m.csv").string() + "' --plot '" +
                   merged + "' --dpi 100");
  ASSERT_EQ(r.status, 0) << r.output;
  r = RunGyrophase("hash '" + single + "' '" + merged + "' --compare");
  EXPECT_EQ(r.status, 0) << r.output;
  // --plot needs the whole table; figure options need --plot; three keys draw nothing.
  r = RunGyrophase("sweep " + request + " --shard 0/2 -o p.json --plot x.png", dir_.string());
  EXPECT_EQ(r.status, 2) << r.output;
  r = RunGyrophase("sweep " + request + " --dpi 100", dir_.string());
  EXPECT_EQ(r.status, 2) << r.output;
  r = RunGyrophase("sweep " + request + " --vary 'suspension.kappa=[40, 60]' --plot x.png",
                   dir_.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--plot: 3 varied keys"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

}  // namespace
}  // namespace gyrophase::testing
