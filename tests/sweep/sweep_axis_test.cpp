// --vary specs and the grid's point order (sweep/sweep_axis.h, sweep/sweep_request.h).

#include "sweep/sweep_axis.h"

#include <gtest/gtest.h>

#include "model/error.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_request.h"
#include "sweep/sweep_run.h"

namespace gyrophase::sweep {
namespace {

std::vector<double> Numbers(const SweepAxis& a) {
  std::vector<double> v;
  for (const SweepValue& x : a.values) v.push_back(x.number.value());
  return v;
}

TEST(SweepAxis, LinearRangeHasExactEndpointsAndDecimalSteps) {
  const SweepAxis a = ParseVary("suspension.filter.T4=0.01:0.03:5", "--vary");
  EXPECT_EQ(a.key, "suspension.filter.T4");
  EXPECT_EQ(a.spacing, AxisSpacing::kLinear);
  // The values a user writes: 0.02, not 0.019999999999999997 (15-digit rounding).
  EXPECT_EQ(Numbers(a), (std::vector<double>{0.01, 0.015, 0.02, 0.025, 0.03}));
  EXPECT_EQ(a.values[2].toml, "0.02");
}

TEST(SweepAxis, LogRangeIsGeometric) {
  const SweepAxis a = ParseVary("suspension.kappa = 1:1000:4:log", "--vary");
  EXPECT_EQ(a.spacing, AxisSpacing::kLog);
  EXPECT_EQ(Numbers(a), (std::vector<double>{1, 10, 100, 1000}));
}

TEST(SweepAxis, ListKeepsTomlValuesInOrder) {
  const SweepAxis a = ParseVary("spin.omega=[\"stationary\", 50, 2.5]", "--vary");
  ASSERT_EQ(a.values.size(), 3u);
  EXPECT_EQ(a.values[0].toml, "\"stationary\"");
  EXPECT_FALSE(a.values[0].number);
  EXPECT_EQ(a.values[1].toml, "50");
  EXPECT_EQ(a.values[2].number, 2.5);
  const SweepAxis d = ParseVary("rotor.unbalance_direction=[[0, 1, 0.1], [1, 0, 0]]", "--vary");
  EXPECT_EQ(d.values[0].toml, "[0, 1, 0.1]");
}

TEST(SweepAxis, MalformedSpecsNameTheOriginAndWhatIsAllowed) {
  for (const char* bad :
       {"suspension.kappa", "=1:2:3", "suspension.kappa=", "suspension.kappa=1:2",
        "suspension.kappa=1:2:0", "suspension.kappa=1:2:x", "suspension.kappa=0:2:3:log",
        "suspension.kappa=1:2:3:lin", "suspension.kappa=1:1:3", "suspension.kappa=1:2:1",
        "suspension.kappa=[]", "suspension.kappa=[1, 2", "sweep.vary=[1]",
        "suspension.kappa=1:2:2000000"}) {
    try {
      ParseVary(bad, "--vary");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("--vary"), std::string::npos) << m;
      EXPECT_NE(m.find("allowed:"), std::string::npos) << m;
    }
  }
}

TEST(SweepGrid, PointsAreRowMajorFirstKeySlowest) {
  SweepRequest r;
  r.axes = {ParseVary("a.x=[1, 2]", "t"), ParseVary("a.y=[10, 20, 30]", "t")};
  r.compute = {SweepQuantity::kSpeeds};
  EXPECT_EQ(r.PointCount(), 6u);
  EXPECT_EQ(r.Coordinates(4), (std::vector<std::size_t>{1, 1}));
  EXPECT_EQ(r.PointOverrides(5), (std::vector<std::string>{"a.x=2", "a.y=30"}));
}

TEST(SweepGrid, TooManyPointsAreRefusedBeforeAnyAllocation) {
  SweepRequest r;
  for (int i = 0; i < 3; ++i)
    r.axes.push_back(ParseVary("k" + std::to_string(i) + ".x=1:2:1000", "t"));
  r.compute = {SweepQuantity::kSpeeds};
  EXPECT_THROW(CheckRequest(r), InputError);  // 1e9 points
}

TEST(SweepShards, SlicesAreContiguousBalancedAndCoverEveryPoint) {
  for (std::size_t points : {1u, 7u, 10u, 1000u})
    for (std::size_t n : {1u, 2u, 3u, 4u, 16u}) {
      std::size_t expected_first = 0;
      for (std::size_t k = 0; k < n; ++k) {
        std::size_t first = 0, end = 0;
        SliceOf({k, n}, points, first, end);
        EXPECT_EQ(first, expected_first);
        EXPECT_LE(end - first, points / n + 1);  // balanced to one point
        EXPECT_GE(end - first, points / n);
        expected_first = end;
      }
      EXPECT_EQ(expected_first, points);
    }
}

TEST(SweepPoints, CsvCellsAreTomlValues) {
  const auto axes = ParsePoints(
      "suspension.tau, spin.omega,rotor.unbalance_direction\n"
      "0.2,50,\"[0, 1, 0]\"\n"
      "\n"
      "0.3,\"\"\"stationary\"\"\",\"[1, 0, 0]\"\n",
      "p.csv");
  ASSERT_EQ(axes.size(), 3u);
  EXPECT_EQ(axes[1].key, "spin.omega");
  EXPECT_EQ(axes[0].values[1].number, 0.3);
  EXPECT_EQ(axes[1].values[1].toml, "\"stationary\"");
  EXPECT_EQ(axes[2].values[0].toml, "[0, 1, 0]");
  try {
    ParsePoints("a.b,c.d\n1\n", "p.csv");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.csv:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gyrophase::sweep
