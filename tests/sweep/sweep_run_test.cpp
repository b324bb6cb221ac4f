// Running sweeps (sweep/sweep_run.h, sweep_evaluate.h, sweep_output.h): results at the points
// against the paper's closed forms, refinement against a closed-form boundary, the same table
// for any thread count and sharding, parts that read back intact.

#include "sweep/sweep_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "io/scene_file.h"
#include "model/error.h"
#include "sweep/sweep_output.h"

namespace gyrophase::sweep {
namespace {

std::string StaticRegulatorScene() {
  std::ifstream in(GYROPHASE_SOURCE_DIR "/assets/scenes/static_regulator.toml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The static regulator (2.4) with T1 = 0 of assets/scenes/static_regulator.toml: T = 0.05,
// ε = 0.05. Its one stationary speed (paper (2.10), corrected: docs/model.md §2) is
// Ω1² = (τ(1−ε) − T)/(τ²Tε), which exists for τ > τ* = T/(1−ε).
constexpr double kT = 0.05, kEps = 0.05;
double ClosedFormSpeed(double tau) {
  return std::sqrt((tau * (1 - kEps) - kT) / (tau * tau * kT * kEps));
}

SweepRequest TauRequest(const std::string& spec) {
  SweepRequest r;
  r.scene_text = StaticRegulatorScene();
  r.scene_source = "static_regulator.toml";
  r.axes = {ParseVary("suspension.tau=" + spec, "--vary")};
  r.compute = {SweepQuantity::kSpeeds};
  CheckRequest(r);
  return r;
}

template <typename T>
const T& Cell(const SweepColumns& c, const SweepRow& row, std::string_view name) {
  return std::get<T>(row[c.Index(name)]);
}

TEST(SweepRun, SpeedsMatchTheClosedFormOfTheStaticRegulator) {
  const SweepRequest r = TauRequest("0.06:0.3:9");
  const SweepEvaluator evaluator(r);
  const SweepPart part = RunShard(evaluator, {0, 1}, 2);
  ASSERT_EQ(part.point_rows.size(), 9u);  // one speed per point
  const SweepColumns& c = evaluator.Columns();
  for (const SweepRow& row : part.point_rows) {
    const double tau = Cell<double>(c, row, "suspension.tau");
    // Tolerance: the speed is the root of the torque numerator to full double precision, and
    // the closed form loses a few ulps in its subtraction τ(1−ε) − T; 1e-12 relative covers
    // both with room (measured: < 1e-14).
    EXPECT_NEAR(Cell<double>(c, row, "omega"), ClosedFormSpeed(tau), 1e-12 * ClosedFormSpeed(tau))
        << "tau " << tau;
    EXPECT_EQ(Cell<std::string>(c, row, "stability"), "unstable");  // (2.10): braking below
  }
}

TEST(SweepRun, RefinementLocatesTheSpeedThatAppearsAtTauStar) {
  // τ* = T/(1−ε) = 0.0526315…, between grid points 0.0525 and 0.053; the closed loop does not
  // hold the rotor there ("-invalid") and becomes stable between 0.0535 and 0.054: a second
  // boundary, after the first in edge order.
  SweepRequest r = TauRequest("0.052:0.054:5");
  r.refine = RefineRequest{SweepQuantity::kSpeeds, 1e-9};
  CheckRequest(r);
  const SweepEvaluator evaluator(r);
  const SweepPart part = RunShard(evaluator, {0, 1}, 2);
  ASSERT_EQ(part.boundary_rows.size(), 2u);
  const SweepColumns& c = evaluator.Columns();
  const SweepRow& b = part.boundary_rows.front();
  const double tau_star = kT / (1 - kEps);
  const double width = Cell<double>(c, b, "boundary_width");
  // The bracket is tolerance × spacing (0.0005) wide at most, and holds τ*.
  EXPECT_LE(width, 1e-9 * 0.0005 * (1 + 1e-12));
  EXPECT_NEAR(Cell<double>(c, b, "suspension.tau"), tau_star, 0.5 * width + 1e-16);
  EXPECT_EQ(Cell<std::string>(c, b, "lower_signature"), "0s0u-invalid");
  EXPECT_EQ(Cell<std::string>(c, b, "upper_signature"), "0s1u-invalid");
  const SweepRow& stability = part.boundary_rows.back();
  EXPECT_EQ(Cell<std::string>(c, stability, "lower_signature"), "0s1u-invalid");
  EXPECT_EQ(Cell<std::string>(c, stability, "upper_signature"), "0s1u");
  EXPECT_EQ(Cell<std::string>(c, b, "result"), "boundary");
}

std::vector<SweepRow> Whole(const SweepEvaluator& e, std::size_t shards, int jobs) {
  std::vector<SweepPart> parts;
  for (std::size_t k = 0; k < shards; ++k) parts.push_back(RunShard(e, {k, shards}, jobs));
  return Assemble(parts);
}

TEST(SweepRun, TheTableIsTheSameForAnyJobsAndSharding) {
  SweepRequest r = TauRequest("0.04:0.2:13");
  r.axes.push_back(ParseVary("suspension.kappa=[40, 60, 80]", "--vary"));
  r.compute = {SweepQuantity::kClosedLoop, SweepQuantity::kSpeeds};
  r.refine = RefineRequest{SweepQuantity::kSpeeds, 1e-6};
  CheckRequest(r);
  const SweepEvaluator evaluator(r);
  const auto& columns = evaluator.Columns().All();
  const std::string one = SweepCsv(columns, Whole(evaluator, 1, 1));
  EXPECT_EQ(SweepCsv(columns, Whole(evaluator, 1, 2)), one);
  EXPECT_EQ(SweepCsv(columns, Whole(evaluator, 4, 2)), one);
  EXPECT_EQ(SweepCsv(columns, Whole(evaluator, 39, 1)), one);  // one point per shard
  EXPECT_NE(one.find(",boundary,"), std::string::npos);
}

TEST(SweepRun, PartsReadBackToTheSameRowsAndRefuseDamage) {
  const SweepRequest r = TauRequest("0.06:0.3:5");
  const SweepEvaluator evaluator(r);
  const SweepPart part = RunShard(evaluator, {1, 2}, 1);
  SweepProvenance p;
  p.version = "test";
  p.request = CanonicalRequest(r, "test");
  p.request_hash = RequestHash(r, "test");
  const std::string text = PartJson(evaluator.Columns().All(), part, p);
  const ParsedPart back = ParsePart(text, "part.json");
  EXPECT_EQ(back.part.shard.index, 1u);
  EXPECT_EQ(back.part.first_point, 2u);
  EXPECT_EQ(SweepCsv(back.columns, back.part.point_rows),
            SweepCsv(evaluator.Columns().All(), part.point_rows));
  std::string damaged = text;
  const auto at = damaged.find("unstable");
  ASSERT_NE(at, std::string::npos);
  damaged.replace(at, 8, "stable!!");
  EXPECT_THROW(ParsePart(damaged, "part.json"), InputError);
  EXPECT_THROW(ParsePart("{}", "part.json"), InputError);
  EXPECT_THROW(ParsePart("not json", "part.json"), InputError);
}

TEST(SweepRun, AQuantityUndefinedAtAPointIsAnErrorRowNotAFailure) {
  // topology at omega = "stationary" where the static regulator has no stable speed.
  SweepRequest r = TauRequest("[0.2]");
  r.overrides = {"spin.omega=\"stationary\""};
  r.compute = {SweepQuantity::kTopology};
  const SweepEvaluator evaluator(r);
  const SweepPart part = RunShard(evaluator, {0, 1}, 1);
  ASSERT_EQ(part.point_rows.size(), 1u);
  const SweepColumns& c = evaluator.Columns();
  EXPECT_EQ(Cell<std::string>(c, part.point_rows[0], "status"), "error");
  EXPECT_NE(Cell<std::string>(c, part.point_rows[0], "message").find("stationary"),
            std::string::npos);
}

TEST(SweepRun, AValueTheSceneRefusesStopsTheSweepNamingTheVary) {
  const SweepRequest r = TauRequest("[0.2, -1]");
  const SweepEvaluator evaluator(r);
  try {
    RunShard(evaluator, {0, 1}, 2);
    ADD_FAILURE();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("(from --vary)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gyrophase::sweep
