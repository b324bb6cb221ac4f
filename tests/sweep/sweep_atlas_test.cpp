// The atlas data of a sweep table (sweep/sweep_atlas.h): curves, folds, map categories and
// boundary lines, from tables built here (the expected values are the table's own cells).

#include "sweep/sweep_atlas.h"

#include <gtest/gtest.h>

#include "model/error.h"

namespace gyrophase::sweep {
namespace {

// A table of `speeds` rows over one key: per point a list of (Ω, stability).
struct SpeedTable {
  SweepRequest request;
  std::unique_ptr<SweepColumns> columns;
  std::vector<SweepRow> rows;

  SpeedTable(const std::string& vary, bool refine) {
    request.axes = {ParseVary(vary, "t")};
    request.compute = {SweepQuantity::kSpeeds};
    if (refine) request.refine = RefineRequest{SweepQuantity::kSpeeds, 1e-6};
    columns = std::make_unique<SweepColumns>(request);
  }
  void Point(std::size_t p, const std::vector<std::pair<double, std::string>>& speeds) {
    for (std::size_t i = 0; i < std::max<std::size_t>(speeds.size(), 1); ++i) {
      SweepRow row = columns->EmptyRow();
      columns->Set(row, "point", static_cast<std::int64_t>(p));
      columns->Set(row, request.axes[0].key, *request.axes[0].values[p].number);
      columns->Set(row, "result", std::string("speeds"));
      columns->Set(row, "status", std::string("ok"));
      columns->Set(row, "suspension_holds", true);
      columns->Set(row, "speeds", static_cast<std::int64_t>(speeds.size()));
      if (!speeds.empty()) {
        columns->Set(row, "speed", static_cast<std::int64_t>(i));
        columns->Set(row, "omega", speeds[i].first);
        columns->Set(row, "stability", speeds[i].second);
      }
      rows.push_back(row);
    }
  }
  void Boundary(double x, const std::string& lower, const std::string& upper) {
    SweepRow row = columns->EmptyRow();
    columns->Set(row, request.axes[0].key, x);
    columns->Set(row, "result", std::string("boundary"));
    columns->Set(row, "status", std::string("ok"));
    columns->Set(row, "boundary_key", request.axes[0].key);
    columns->Set(row, "lower_signature", lower);
    columns->Set(row, "upper_signature", upper);
    rows.push_back(row);
  }
};

TEST(SweepAtlas, SpeedBranchesFollowTheSignatureAndAFoldIsMarked) {
  SpeedTable t("k.x=[1, 2, 3, 4]", true);
  t.Point(0, {{10, "stable"}});
  t.Point(1, {{11, "stable"}});
  t.Point(2, {{12, "stable"}, {30, "unstable"}, {34, "stable"}});
  t.Point(3, {{13, "stable"}, {28, "unstable"}, {36, "stable"}});
  t.Boundary(2.5, "1s0u", "2s1u");
  const SweepAtlas atlas =
      AtlasOfTable(t.columns->All(), t.rows, AtlasAxesOf(t.request), std::nullopt);
  ASSERT_TRUE(atlas.curve);
  const plot::AtlasCurveData& c = *atlas.curve;
  ASSERT_EQ(c.series.size(), 2u);
  EXPECT_EQ(c.series[0].label, "stable speed");
  EXPECT_TRUE(c.series[0].emphasised);
  EXPECT_FALSE(c.series[1].emphasised);
  // Stable: points 0-1 (one speed), then the lowest and highest of points 2-3.
  ASSERT_EQ(c.series[0].branches.size(), 3u);
  EXPECT_EQ(c.series[0].branches[0], (std::vector<Eigen::Vector2d>{{1, 10}, {2, 11}}));
  EXPECT_EQ(c.series[1].branches[0], (std::vector<Eigen::Vector2d>{{3, 30}, {4, 28}}));
  // The fold: the count changes by two across x = 2.5; the closest pair on the richer side
  // (point 2: 30 and 34) meet there.
  ASSERT_EQ(c.marks.size(), 1u);
  EXPECT_EQ(c.marks[0], Eigen::Vector2d(2.5, 32));
}

TEST(SweepAtlas, AMapCellHasItsPointsCategoryAndBoundariesJoinIntoLines) {
  SweepRequest r;
  r.axes = {ParseVary("k.x=1:4:4", "t"), ParseVary("k.y=[30, 10, 20]", "t")};  // y unsorted
  r.compute = {SweepQuantity::kTopology};
  r.refine = RefineRequest{SweepQuantity::kTopology, 1e-6};
  const SweepColumns columns(r);
  std::vector<SweepRow> rows;
  for (std::size_t p = 0; p < r.PointCount(); ++p) {
    SweepRow row = columns.EmptyRow();
    const auto c = r.Coordinates(p);
    columns.Set(row, "point", static_cast<std::int64_t>(p));
    columns.Set(row, "k.x", *r.axes[0].values[c[0]].number);
    columns.Set(row, "k.y", *r.axes[1].values[c[1]].number);
    columns.Set(row, "result", std::string("topology"));
    const bool left = c[0] < 2;
    columns.Set(row, "status", std::string(c[0] == 3 && c[1] == 0 ? "error" : "ok"));
    columns.Set(row, "signature", std::string(left ? "4c2s-het" : "4c2s-hom"));
    rows.push_back(row);
  }
  for (double y : {10.0, 20.0, 30.0}) {
    SweepRow b = columns.EmptyRow();
    columns.Set(b, "k.x", 2.5);
    columns.Set(b, "k.y", y);
    columns.Set(b, "result", std::string("boundary"));
    columns.Set(b, "lower_signature", std::string("4c2s-het"));
    columns.Set(b, "upper_signature", std::string("4c2s-hom"));
    rows.push_back(b);
  }
  const SweepAtlas atlas = AtlasOfTable(columns.All(), rows, AtlasAxesOf(r), std::nullopt);
  ASSERT_TRUE(atlas.map);
  const plot::AtlasMapData& m = *atlas.map;
  EXPECT_EQ(m.y, (std::vector<double>{10, 20, 30}));
  // In order of first appearance over the points.
  EXPECT_EQ(m.categories, (std::vector<std::string>{"4c2s-het", "4c2s-hom", "not defined"}));
  // Cell (x = 4, y = 30): point 9 (x index 3, y index 0 of the request), "not defined".
  EXPECT_EQ(m.category[3 * 3 + 2], 2);
  EXPECT_EQ(m.category[0 * 3 + 0], 0);  // x = 1, y = 10
  EXPECT_EQ(m.category[2 * 3 + 1], 1);  // x = 3, y = 20
  ASSERT_EQ(m.boundary_lines.size(), 1u);
  EXPECT_EQ(m.boundary_lines[0].size(), 3u);
}

TEST(SweepAtlas, WhatCannotBeDrawnIsAnInputError) {
  SweepRequest r;
  r.axes = {ParseVary("k.x=[1, 2]", "t"), ParseVary("k.y=[1, 2]", "t"),
            ParseVary("k.z=[1, 2]", "t")};
  r.compute = {SweepQuantity::kSpeeds};
  const SweepColumns columns(r);
  EXPECT_THROW(AtlasOfTable(columns.All(), {}, AtlasAxesOf(r), std::nullopt), InputError);
  SweepRequest s;
  s.axes = {ParseVary("spin.omega=[\"stationary\", 50]", "t")};
  EXPECT_THROW(AtlasAxesOf(s), InputError);
  s.axes = {ParseVary("k.x=[1, 2]", "t")};
  s.list = true;
  EXPECT_THROW(AtlasAxesOf(s), InputError);
}

}  // namespace
}  // namespace gyrophase::sweep
