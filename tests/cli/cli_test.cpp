#include "cli_test.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/sha256.h"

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

// CLI11's own parse errors read as gyrophase's (prefix, exit 2), with the nearest command or
// option named where one is near, and the help to run.
TEST_F(Cli, ParseErrorsHaveThePrefixAndSuggestTheNearestName) {
  auto r = RunGyrophase("portrait --dpii 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output.rfind("gyrophase: error: ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("(did you mean '--dpi'?)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Run 'gyrophase portrait --help'"), std::string::npos) << r.output;
  r = RunGyrophase("portarit");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("(did you mean 'portrait'?)"), std::string::npos) << r.output;
  r = RunGyrophase("spinup --zzzzzzzzzz");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output.find("did you mean"), std::string::npos) << r.output;  // nothing near
  r = RunGyrophase("portrait --dpi");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output.rfind("gyrophase: error: ", 0), 0u) << r.output;
  r = RunGyrophase("help drift");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, RunGyrophase("drift --help").output);
  EXPECT_EQ(RunGyrophase("help nothing").status, 2);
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

namespace gyrophase {
namespace {

// The default scene's portrait (the paper's Fig. 2 case: d close to the middle axis) through
// the command line: the topology that docs/model.md §4 predicts.
TEST_F(Cli, PortraitJsonOfTheDefaultScene) {
  const auto r = RunGyrophase("portrait --json out.json", dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir_ / "out.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["equilibria"].size(), 6u);  // 2 minima, 2 saddles, 2 maxima: 4 − 2 = 2 (Euler)
  int saddles = 0;
  double previous = -1e300;
  for (const auto& e : j["equilibria"]) {
    EXPECT_GE(e["U"].get<double>(), previous) << "sorted by U";
    previous = e["U"].get<double>();
    saddles += e["type"] == "saddle";
  }
  EXPECT_EQ(saddles, 2);
  ASSERT_EQ(j["separatrices"].size(), 2u);
  for (const auto& s : j["separatrices"]) EXPECT_EQ(s["kind"], "homoclinic");  // figure-eights
  int seams = 0;
  for (const auto& f : j["families"]) seams += f["class"] == "seam";
  EXPECT_EQ(seams, 1);
  for (const auto& o : j["orbits"]) {
    EXPECT_GT(o["period"].get<double>(), 0.0);
    if (o["class"] == "seam") {
      EXPECT_TRUE(o["h_changes_sign"].get<bool>());
    }
  }
}

// validate: the JSON summary of both models and the rows; the CSV has the JSON's rows; bad
// options exit 2 and leave no file.
TEST_F(Cli, ValidateWritesBothModelsAndRefusesBadOptions) {
  auto r = RunGyrophase("validate --t-end 10 --json out.json --csv out.csv", dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir_ / "out.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* model : {"full", "averaged"})
    for (const char* key : {"delta_L", "delta_rho", "delta_sigma"})
      EXPECT_TRUE(j["summary"][model][key].is_number()) << model << " " << key;
  for (const char* key : {"max_rel_error_L", "max_error_rho", "max_error_sigma", "max_error_n"})
    EXPECT_GE(j["summary"][key].get<double>(), 0.0) << key;
  EXPECT_GT(j["statistics"]["full_steps"].get<long>(), 0);
  const std::size_t rows = j["series"]["t"].size();
  EXPECT_EQ(rows, 201u);  // settle, 200 intervals of (T − settle)/200
  EXPECT_DOUBLE_EQ(j["series"]["t"].back().get<double>(), 10.0);
  std::ifstream csv(dir_ / "out.csv");
  std::string line;
  std::size_t lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, rows + 1);
  for (const char* bad : {"--t-end 1", "--t-end 10 --window 0", "--t-end 10 --from 0,0,0",
                          "--t-end 10 --settle 0.01", "--t-end 10 --rtol 1"}) {
    SCOPED_TRACE(bad);
    r = RunGyrophase(std::string("validate ") + bad + " --json bad.json", dir_.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("allowed"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "bad.json"));
  }
}

TEST_F(Cli, OrbitThroughAPoint) {
  const auto r = RunGyrophase("orbit --from 0.1,0.9,0.3 --json out.json --points", dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir_ / "out.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_GT(j["period"].get<double>(), 0.0);
  EXPECT_NEAR(j["mean_sigma_rate"].get<double>(), -0.2 * j["mean_h"].get<double>(),
              1e-12);  // −(Mge/L)⟨h⟩ with Mge = 2, L = 10 in the default scene's [portrait]
  EXPECT_GT(j["points"].size(), 10u);
}

TEST_F(Cli, PortraitBadInputExitsTwo) {
  EXPECT_EQ(RunGyrophase("orbit --from 0,0,0").status, 2);
  EXPECT_EQ(RunGyrophase("orbit --level 1000").status, 2);
  const std::string zero_d = Write("d.toml", "[rotor]\nunbalance_direction = [0, 0, 0]\n");
  const auto r = RunGyrophase("portrait '" + zero_d + "' --json out.json", dir_.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unbalance_direction"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out.json"));
}

}  // namespace
// Hostile work (issue 11 §2): a scene far too stiff for the span ran for minutes; t_end = 1e308
// was an internal CVODE failure. Both are now input errors (exit 2) naming what is allowed, and
// leave no partial CSV.
TEST_F(Cli, SimulateOutOfTheModelsReachExitsTwo) {
  const std::string stiff = Write("stiff.toml",
                                  "[rotor]\nunbalance = 1e12\n[suspension]\ngain = 1e-12\n"
                                  "[spin]\nn = [0.6, 0.3, 0.74]\n");
  const std::string csv = (dir_ / "rows.csv").string();
  // The scene domain refuses it before any integration (the budget itself: bounded_work_test).
  auto r = RunGyrophase("simulate '" + stiff + "' --t-end 0.5 --csv '" + csv + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("stiff.toml:2:13: [rotor] unbalance = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("radius of gyration"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
  r = RunGyrophase("simulate --t-end 1e308");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("at most 1e9"), std::string::npos) << r.output;
  r = RunGyrophase("simulate --t-end 10 --dt 1e-6 --json -");  // 1e7 rows
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("allowed: at most 1000000 rows with --json"), std::string::npos)
      << r.output;
}

}  // namespace gyrophase

namespace gyrophase::testing {
namespace {

// Every scene command's JSON says what made it: version, command line, scene name and SHA-256
// of its file, the --set overrides and the units of its quantities; no time, no host.
TEST(Provenance, EveryJsonOutputCarriesItsProvenance) {
  const std::string scene = GYROPHASE_SOURCE_DIR "/assets/scenes/static_regulator.toml";
  const std::string sha = io::Sha256OfFile(scene);
  for (const std::string command :
       {"spinup",
        "portrait --set portrait.kinetic_moment=10 --set portrait.gravity_moment=2 "
        "--set portrait.suspension_term=0.4",
        "orbit --from 0.6,0.3,0.74 --set portrait.kinetic_moment=10 --set "
        "portrait.gravity_moment=2 --set portrait.suspension_term=0.4",
        "simulate --t-end 1 --set 'spin.n=[0.6,0.3,0.74]'",
        "validate --t-end 30 --from 0.6,0.3,0.74"}) {
    const std::string args =
        command.substr(0, command.find(' ')) + " " + scene +
        (command.find(' ') == std::string::npos ? std::string()
                                                : command.substr(command.find(' '))) +
        " --json -";
    const RunResult r = RunGyrophase(args + " 2>/dev/null");
    ASSERT_EQ(r.status, 0) << args << "\n" << r.output;
    const nlohmann::json j = nlohmann::json::parse(r.output);
    ASSERT_TRUE(j.contains("provenance")) << args;
    const nlohmann::json& p = j["provenance"];
    EXPECT_EQ(p["gyrophase"].get<std::string>().empty(), false);
    EXPECT_EQ(p["command_line"], "gyrophase " + args) << args;
    EXPECT_EQ(p["scene_sha256"], sha) << args;
    EXPECT_EQ(p["set"].size(), command.find("--set portrait") != std::string::npos ? 3u
                               : command.find("--set") != std::string::npos        ? 1u
                                                                                   : 0u)
        << args;
    EXPECT_GT(p["units"].size(), 3u) << args;
    for (const char* forbidden : {"time", "date", "host"})
      for (auto it = p.begin(); it != p.end(); ++it)
        EXPECT_EQ(it.key().find(forbidden), std::string::npos) << it.key();
  }
}

// A CSV output stays a plain table; FILE.csv.json beside it names its columns (in the CSV's
// order, with units) and carries the provenance.
TEST(CsvSidecar, SimulateAndSweepDescribeTheirColumns) {
  const fs::path dir =
      fs::temp_directory_path() / ("gyrophase_sidecar_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto header = [](const fs::path& csv) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    return line;
  };
  const auto fields = [](const fs::path& json) {
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    std::string names;
    for (const auto& f : j["schema"]["fields"])
      names += (names.empty() ? "" : ",") + f["name"].get<std::string>();
    EXPECT_EQ(j["profile"], "tabular-data-resource");
    EXPECT_TRUE(j["provenance"].contains("scene_sha256"));
    return names;
  };
  auto r = RunGyrophase("simulate --t-end 1 --set 'spin.n=[0.6,0.3,0.74]' --csv '" +
                        (dir / "s.csv").string() + "' 2>/dev/null");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(fields(dir / "s.csv.json"), header(dir / "s.csv"));
  r = RunGyrophase("sweep --vary suspension.filter.T4=0.01:0.03:3 --compute speeds -o '" +
                   (dir / "w.csv").string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(fields(dir / "w.csv.json"), header(dir / "w.csv"));
  fs::remove_all(dir);
}

TEST(Verbosity, QuietSaysNothingButWritesTheOutputsVerboseAddsResources) {
  auto r = RunGyrophase("spinup -q");  // the default scene warns (bandwidth) without -q
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, "");
  r = RunGyrophase("spinup --quiet --json -");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(nlohmann::json::parse(r.output).contains("stationary_speeds"), true);
  r = RunGyrophase("spinup --verbose");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("gyrophase: verbose: spinup: wall "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("peak memory"), std::string::npos) << r.output;
  EXPECT_EQ(RunGyrophase("spinup -q --verbose").status, 2);
  EXPECT_EQ(RunGyrophase("spinup -q --strict").status, 3);  // the status still tells
}

// The text report names the units and says when [portrait] replaces the scene's physics (the
// default scene's portrait is of its [portrait] coefficients: U ≈ 45 J, where simulate's U2 of
// the rotor is about 1300 J).
TEST(PortraitReport, SaysWhenPortraitOverridesReplaceThePhysicsAndGivesUnits) {
  auto r = RunGyrophase("portrait 2>/dev/null");
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("Note: the scene's [portrait] table sets kinetic_moment (L), "
                          "gravity_moment (M g e), suspension_term (e² Re N1) instead of the "
                          "rotor and suspension"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(" N·m·s"), std::string::npos);
  EXPECT_NE(r.output.find(" J  T = "), std::string::npos);
  r = RunGyrophase("portrait " GYROPHASE_SOURCE_DIR
                   "/assets/scenes/filter_stationary.toml 2>/dev/null");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("Note: the scene's [portrait]"), std::string::npos) << r.output;
}

TEST(PortraitJson, PolylinesOnlyWithPointsAndPolesAsReIm) {
  auto r = RunGyrophase("portrait --json - 2>/dev/null");
  ASSERT_EQ(r.status, 0);
  nlohmann::json j = nlohmann::json::parse(r.output);
  ASSERT_FALSE(j["orbits"].empty());
  EXPECT_FALSE(j["orbits"][0].contains("points"));
  EXPECT_FALSE(j["separatrices"][0].contains("branches"));
  r = RunGyrophase("portrait --json - --points 2>/dev/null");
  j = nlohmann::json::parse(r.output);
  EXPECT_GT(j["orbits"][0]["points"].size(), 10u);
  EXPECT_EQ(j["separatrices"][0]["branches"].size(), 4u);
  r = RunGyrophase("spinup --json - -q");  // -q: the default scene warns on stderr
  j = nlohmann::json::parse(r.output);
  const nlohmann::json& pole = j["closed_loop"]["x"]["poles"][0];
  EXPECT_TRUE(pole.contains("re") && pole.contains("im")) << pole;
}

// portrait --csv: the orbits long-format; each orbit's points on the unit sphere, s and t
// increasing from 0, and the time average of h over the CSV's own t (trapezoids) equal to the
// tracer's ⟨h⟩ of the JSON (its Taylor dense output: an independent integral). Tolerance 2e-4:
// the trapezoid rule over points at most 0.03 rad apart errs by O(spacing²) of h's range
// (≤ 2); measured at most 8e-5 on the default scene's 20 orbits.
TEST(PortraitCsv, OrbitsLongFormatTimeAveragesAgreeWithTheTracer) {
  const auto csv = RunGyrophase("portrait --csv - -q");
  ASSERT_EQ(csv.status, 0);
  const nlohmann::json j = nlohmann::json::parse(RunGyrophase("portrait --json - -q").output);
  std::istringstream in(csv.output);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "orbit,family,class,s,t,nx,ny,nz,h");
  struct Sample {
    double s, t, h;
  };
  std::map<int, std::vector<Sample>> orbits;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
    ASSERT_EQ(c.size(), 9u) << line;
    const double nx = std::stod(c[5]), ny = std::stod(c[6]), nz = std::stod(c[7]);
    EXPECT_NEAR(nx * nx + ny * ny + nz * nz, 1.0, 1e-12);  // on the sphere (the tracer's 1e-15)
    orbits[std::stoi(c[0])].push_back({std::stod(c[3]), std::stod(c[4]), std::stod(c[8])});
  }
  ASSERT_EQ(orbits.size(), j["orbits"].size());
  for (const auto& [k, v] : orbits) {
    ASSERT_GT(v.size(), 10u);
    EXPECT_EQ(v.front().t, 0.0);
    double integral = 0.0;
    for (std::size_t i = 1; i < v.size(); ++i) {
      EXPECT_GT(v[i].t, v[i - 1].t) << "orbit " << k;
      EXPECT_GT(v[i].s, v[i - 1].s) << "orbit " << k;
      integral += 0.5 * (v[i].h + v[i - 1].h) * (v[i].t - v[i - 1].t);
    }
    const nlohmann::json& o = j["orbits"][static_cast<std::size_t>(k)];
    EXPECT_NEAR(integral / v.back().t, o["mean_h"].get<double>(), 2e-4) << "orbit " << k;
  }
}

}  // namespace
}  // namespace gyrophase::testing
