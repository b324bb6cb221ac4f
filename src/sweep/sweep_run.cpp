#include "sweep/sweep_run.h"

#include <cmath>
#include <cstdint>
#include <map>

#include "sweep/parallel_for.h"

namespace gyrophase::sweep {
namespace {

// An edge of the grid between point and point + stride(axis), whose signatures differ.
struct Edge {
  std::size_t point = 0;
  std::size_t axis = 0;
  std::string lower_signature, upper_signature;
};

bool NumericAxis(const SweepAxis& a) {
  if (a.values.size() < 2) return false;
  for (const SweepValue& v : a.values)
    if (!v.number) return false;
  return true;
}

std::vector<std::size_t> Strides(const SweepRequest& request) {
  std::vector<std::size_t> strides(request.axes.size(), 1);
  for (std::size_t i = request.axes.size(); i-- > 1;)
    strides[i - 1] = strides[i] * request.axes[i].values.size();
  return strides;
}

SweepRow Bisect(const SweepEvaluator& evaluator, const Edge& edge) {
  const SweepRequest& request = evaluator.Request();
  const SweepAxis& axis = request.axes[edge.axis];
  const std::size_t c = request.Coordinates(edge.point)[edge.axis];
  const bool log = axis.spacing == AxisSpacing::kLog;
  double lo = *axis.values[c].number, hi = *axis.values[c + 1].number;
  const double spacing = log ? std::abs(std::log(hi / lo)) : std::abs(hi - lo);
  const double tolerance = request.refine->tolerance * spacing;
  std::string upper = edge.upper_signature;
  for (;;) {
    const double width = log ? std::abs(std::log(hi / lo)) : std::abs(hi - lo);
    if (width <= tolerance) break;
    const double mid = log ? std::sqrt(lo) * std::sqrt(hi) : lo + 0.5 * (hi - lo);
    if (mid == lo || mid == hi) break;  // the bracket is one ulp wide
    const std::string s = evaluator.SignatureAt(edge.point, edge.axis, mid);
    if (s == edge.lower_signature) {
      lo = mid;
    } else {
      hi = mid;
      upper = s;
    }
  }
  const SweepColumns& columns = evaluator.Columns();
  SweepRow row = columns.EmptyRow();
  const std::vector<std::size_t> coordinates = request.Coordinates(edge.point);
  for (std::size_t i = 0; i < request.axes.size(); ++i) {
    const SweepValue& v = request.axes[i].values[coordinates[i]];
    columns.Set(row, request.axes[i].key, v.number ? SweepCell(*v.number) : SweepCell(v.toml));
  }
  const double mid = log ? std::sqrt(lo) * std::sqrt(hi) : lo + 0.5 * (hi - lo);
  columns.Set(row, axis.key, mid);
  columns.Set(row, "result", std::string("boundary"));
  columns.Set(row, "status", std::string("ok"));
  columns.Set(row, "boundary_key", axis.key);
  columns.Set(row, "boundary_width", std::abs(hi - lo));
  columns.Set(row, "lower_signature", edge.lower_signature);
  columns.Set(row, "upper_signature", upper);
  return row;
}

}  // namespace

void SliceOf(ShardSpec shard, std::size_t points, std::size_t& first, std::size_t& end) {
  // ⌊K·P/N⌋: K ≤ N ≤ kMaxShards and P ≤ kMaxSweepPoints, so K·P < 2^64.
  const auto at = [&](std::size_t k) {
    return static_cast<std::size_t>(static_cast<std::uint64_t>(k) * points / shard.count);
  };
  first = at(shard.index);
  end = at(shard.index + 1);
}

SweepPart RunShard(const SweepEvaluator& evaluator, ShardSpec shard, int jobs) {
  const SweepRequest& request = evaluator.Request();
  SweepPart part;
  part.shard = shard;
  SliceOf(shard, request.PointCount(), part.first_point, part.end_point);
  const std::size_t n = part.end_point - part.first_point;
  std::vector<PointResult> results(n);
  ParallelFor(n, jobs,
              [&](std::size_t i) { results[i] = evaluator.Evaluate(part.first_point + i); });
  for (PointResult& r : results)
    for (SweepRow& row : r.rows) part.point_rows.push_back(std::move(row));
  if (!request.refine) return part;

  // The signatures of the neighbours beyond the slice, then the edges whose signatures differ.
  const std::vector<std::size_t> strides = Strides(request);
  std::vector<std::size_t> outside;
  for (std::size_t p = part.first_point; p < part.end_point; ++p)
    for (std::size_t a = 0; a < request.axes.size(); ++a)
      if (NumericAxis(request.axes[a]) &&
          request.Coordinates(p)[a] + 1 < request.axes[a].values.size() &&
          p + strides[a] >= part.end_point)
        outside.push_back(p + strides[a]);
  std::vector<std::string> outside_signatures(outside.size());
  ParallelFor(outside.size(), jobs,
              [&](std::size_t i) { outside_signatures[i] = evaluator.SignatureAt(outside[i]); });
  std::map<std::size_t, std::string> beyond;
  for (std::size_t i = 0; i < outside.size(); ++i) beyond[outside[i]] = outside_signatures[i];
  const auto signature = [&](std::size_t p) -> const std::string& {
    return p < part.end_point ? results[p - part.first_point].signature : beyond.at(p);
  };
  std::vector<Edge> edges;
  for (std::size_t p = part.first_point; p < part.end_point; ++p)
    for (std::size_t a = 0; a < request.axes.size(); ++a) {
      if (!NumericAxis(request.axes[a]) ||
          request.Coordinates(p)[a] + 1 >= request.axes[a].values.size())
        continue;
      const std::string& lower = signature(p);
      const std::string& upper = signature(p + strides[a]);
      if (lower != upper) edges.push_back({p, a, lower, upper});
    }
  part.boundary_rows.resize(edges.size());
  ParallelFor(edges.size(), jobs,
              [&](std::size_t i) { part.boundary_rows[i] = Bisect(evaluator, edges[i]); });
  return part;
}

std::vector<SweepRow> Assemble(const std::vector<SweepPart>& parts) {
  std::vector<SweepRow> rows;
  for (const SweepPart& p : parts)
    rows.insert(rows.end(), p.point_rows.begin(), p.point_rows.end());
  for (const SweepPart& p : parts)
    rows.insert(rows.end(), p.boundary_rows.begin(), p.boundary_rows.end());
  return rows;
}

}  // namespace gyrophase::sweep
