// Scene values from the command line (issue 15 §1): --set KEY=VALUE on every command that reads
// a scene changes the result exactly as editing the file would, its errors read "(from --set)"
// in place of FILE:LINE:COLUMN, a malformed one is exit 2 naming the argument, the figure's
// provenance records the overrides, and '-' reads the scene from standard input.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_test.h"
#include "io/png.h"

namespace gyrophase {
namespace {
namespace fs = std::filesystem;
using testing::RunGyrophase;

class SceneSetCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gyrophase_set_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Slurp(const std::string& name) const {
    std::ifstream in(dir_ / name, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // A JSON output without its "provenance" object, which records how the command was run
  // (its command line and scene name differ between the runs compared; every number must not).
  std::string Results(const std::string& name) const {
    nlohmann::json j = nlohmann::json::parse(Slurp(name));
    EXPECT_TRUE(j.contains("provenance")) << name;
    j.erase("provenance");
    return j.dump(2);
  }
  // Runs `args` in dir_ and returns its output; expects exit status `status`.
  std::string Run(const std::string& args, int status = 0) const {
    const auto r = RunGyrophase(args, dir_.string());
    EXPECT_EQ(r.status, status) << args << "\n" << r.output;
    return r.output;
  }
  fs::path dir_;
};

const std::string kScenes = GYROPHASE_SOURCE_DIR "/assets/scenes/";

// The default scene's text with each `from` replaced by its `to` (each `from` occurs once).
std::string EditedDefault(const std::vector<std::pair<std::string, std::string>>& edits) {
  std::ifstream in(kScenes + "default.toml");
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

TEST_F(SceneSetCli, OverridesChangeTheResultExactlyAsEditingTheFile) {
  // A number in a table the file has, a table it lacks ([suspension.x]), an array, a string.
  std::ofstream(dir_ / "edited.toml") << EditedDefault({{"T4 = 0.02 ", "T4 = 0.021"},
                                                        {"[0.08, 1.0, 0.05]", "[0, 1, 0.1]"},
                                                        {"omega = 50.0", "omega = \"stationary\""}})
                                      << "\n[suspension.x]\nkappa = 80\n";
  Run("spinup edited.toml --json edited.json");
  Run("spinup --set suspension.filter.T4=0.021 " + kScenes +
      "default.toml --set suspension.x.kappa=80 --set 'rotor.unbalance_direction=[0,1,0.1]' "
      "--set 'spin.omega=\"stationary\"' --json set.json");
  Run("spinup " + kScenes + "default.toml --json plain.json");
  EXPECT_EQ(Results("set.json"), Results("edited.json"));
  EXPECT_NE(Results("set.json"), Results("plain.json"));  // the overrides did change the analysis
  // Without SCENE: over the built-in scene, which is default.toml.
  Run("spinup --set suspension.filter.T4=0.021 --set suspension.x.kappa=80 --set "
      "'rotor.unbalance_direction=[0,1,0.1]' --set 'spin.omega=\"stationary\"' --json "
      "builtin.json");
  EXPECT_EQ(Results("builtin.json"), Results("edited.json"));
  // In order: the later of two for one key wins.
  Run("spinup --set suspension.x.kappa=3 --set suspension.x.kappa=80 --set "
      "suspension.filter.T4=0.021 --set 'rotor.unbalance_direction=[0,1,0.1]' --set "
      "'spin.omega=\"stationary\"' --json twice.json");
  EXPECT_EQ(Results("twice.json"), Results("edited.json"));
}

TEST_F(SceneSetCli, EveryCommandThatReadsASceneTakesSetWithFromSetInItsErrors) {
  const std::string expected =
      "gyrophase: error: (from --set): [rotor] mas = 2: unknown key (did you mean 'mass'?); "
      "allowed: inertia, mean_inertia, mass";
  for (const std::string command :
       {"spinup", "portrait", "orbit --level 1", "drift", "simulate --t-end 1",
        "validate --t-end 1", "animate -o out.mp4"}) {
    const std::string output = Run(command + " --set rotor.mas=2", 2);
    EXPECT_NE(output.find(expected), std::string::npos) << command << ": " << output;
  }
  EXPECT_NE(Run("spinup --set suspension.filter.T4=5000", 2)
                .find("gyrophase: error: (from --set): [suspension.filter] T4 = 5000: out of "
                      "range; allowed: a number in [1e-06, 1000] s"),
            std::string::npos);
  EXPECT_NE(Run("spinup --set rotr.mass=1", 2)
                .find("(from --set): rotr = (a table): unknown key (did you mean 'rotor'?)"),
            std::string::npos);
  EXPECT_NE(Run("portrait --set 'spin.omega=\"fast\"'", 2)
                .find("(from --set): [spin] omega = \"fast\": unknown word"),
            std::string::npos);
  EXPECT_EQ(fs::directory_iterator(dir_), fs::directory_iterator());  // nothing written
}

TEST_F(SceneSetCli, AMalformedSetIsExitTwoNamingTheArgumentAndWhatIsAllowed) {
  const std::pair<std::string, std::string> cases[] = {
      {"--set rotor.mass", "--set rotor.mass: no '=' between the key and the value"},
      {"--set rotor.mass=heavy", "--set rotor.mass=heavy: 'heavy' is not one TOML value"},
      {"--set spin.omega=stationary",
       "--set spin.omega=stationary: 'stationary' is not one TOML value"},
      {"--set '[rotor]=1'", "--set [rotor]=1: '[rotor]' is not a TOML key"},
      {"--set rotor.mass.x=1", "--set rotor.mass.x=1: rotor.mass is 1.0, not a table"},
  };
  for (const auto& [argument, expected] : cases) {
    const std::string output = Run("spinup " + argument, 2);
    EXPECT_NE(output.find("gyrophase: error: " + expected), std::string::npos) << output;
    EXPECT_NE(output.find("; allowed: KEY=VALUE with KEY a dotted TOML key"), std::string::npos)
        << output;
  }
  EXPECT_NE(Run("spinup --set", 2).find("--set"), std::string::npos);  // CLI11: no value
}

TEST_F(SceneSetCli, ProvenanceRecordsTheOverridesInOrder) {
  Run("spinup -o set.png --set suspension.x.kappa=80 --set 'spin.omega=\"stationary\"'");
  const io::DecodedPng png = io::ReadPng((dir_ / "set.png").string());
  const auto text = [&](const std::string& key) {
    for (const io::PngText& t : png.text)
      if (t.key == key) return t.value;
    return std::string();
  };
  EXPECT_EQ(text("gyrophase scene"),
            "default with --set suspension.x.kappa=80 --set spin.omega=\"stationary\"");
  EXPECT_EQ(text("gyrophase scene overrides"), "suspension.x.kappa=80\nspin.omega=\"stationary\"");
  EXPECT_EQ(text("gyrophase scene sha256").size(), 64u);  // of the file, before the overrides
  Run("spinup -o plain.png");
  for (const io::PngText& t : io::ReadPng((dir_ / "plain.png").string()).text)
    EXPECT_NE(t.key, "gyrophase scene overrides");  // none without --set
  // The JSON that names its scene (simulate, validate) names the overrides with it.
  Run("simulate --t-end 0.01 --set rotor.mass=2 --json run.json");
  EXPECT_NE(Slurp("run.json").find("\"scene\":\"default with --set rotor.mass=2\""),
            std::string::npos);
}

TEST_F(SceneSetCli, ADashReadsTheSceneFromStandardInput) {
  Run("spinup " + kScenes + "free_body.toml --json file.json");
  Run("spinup - --json stdin.json < " + kScenes + "free_body.toml");
  EXPECT_EQ(Results("stdin.json"), Results("file.json"));
  EXPECT_NE(Run("spinup - < " + kScenes + "free_body.toml").find("scene '<stdin>'"),
            std::string::npos);
  // With --set over it; messages name it <stdin>.
  Run("spinup - --set suspension.x.kappa=80 --json set.json < " + kScenes + "free_body.toml");
  Run("spinup " + kScenes + "free_body.toml --set suspension.x.kappa=80 --json file_set.json");
  EXPECT_EQ(Results("set.json"), Results("file_set.json"));
  std::ofstream(dir_ / "bad.toml") << "[rotor]\nmas = 1\n";
  EXPECT_NE(Run("spinup - < bad.toml", 2)
                .find("gyrophase: error: <stdin>:2:1: [rotor] mas = 1: unknown key (did you "
                      "mean 'mass'?)"),
            std::string::npos);
  // Bounded like a file: more than 1 MiB is refused.
  EXPECT_NE(Run("spinup - < /dev/zero", 2)
                .find("gyrophase: error: <stdin>: cannot read the scene (TOML): it has more "
                      "than 1048576 bytes, over the limit"),
            std::string::npos);
}

}  // namespace
}  // namespace gyrophase
