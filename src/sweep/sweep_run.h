#pragma once
// Running a sweep, whole or one shard of it, on a pool of threads.
//
// Shards. The points 0..P−1 are cut into N contiguous slices, shard K holding
// [⌊K·P/N⌋, ⌊(K+1)·P/N⌋): deterministic and balanced to one point. With --refine, the edge
// between grid neighbours i < j (j = i + the stride of one axis) belongs to the shard of i,
// which evaluates j's signature itself when j lies beyond its slice. So the parts of all N
// shards, concatenated in K order (point rows, then boundary rows), are exactly the table of the
// whole run (Assemble), and a single run is the one shard 0/1.
//
// Threads. Points (and then the edges to bisect) are handed out one at a time from an atomic
// counter to `jobs` threads; each result is stored at its index, so the rows come out in the
// same order whatever `jobs` is. A SceneError at some point stops the run: the one at the
// lowest point index is rethrown (the same one for any `jobs`).
//
// Refinement (--refine Q). Along every numeric axis, between grid neighbours whose Q signatures
// differ (sweep_evaluate.h), the value of that axis is bisected (geometrically on a log axis)
// until the bracket is at most tolerance × its grid spacing; the bracket's lower end keeps the
// lower point's signature. One boundary is located per edge (where a cell holds several, the
// one bisection reaches). The boundary row holds the other keys at the lower point's values,
// the bisected key at the bracket's midpoint, the bracket's width and both signatures.

#include <cstddef>
#include <vector>

#include "sweep/sweep_evaluate.h"
#include "sweep/sweep_table.h"

namespace gyrophase::sweep {

inline constexpr std::size_t kMaxShards = 1'000'000;

struct ShardSpec {
  std::size_t index = 0;  // K, 0-based
  std::size_t count = 1;  // N in 1..kMaxShards
};

struct SweepPart {
  ShardSpec shard;
  std::size_t first_point = 0, end_point = 0;  // the slice [first_point, end_point)
  std::vector<SweepRow> point_rows;            // of the slice's points, in point order
  std::vector<SweepRow> boundary_rows;         // of the edges the shard owns, by (point, axis)
};

// The slice of shard `shard` among `points` points.
void SliceOf(ShardSpec shard, std::size_t points, std::size_t& first, std::size_t& end);

// Evaluates shard `shard` of the evaluator's request with `jobs` ≥ 1 threads.
SweepPart RunShard(const SweepEvaluator& evaluator, ShardSpec shard, int jobs);

// The rows of the whole table from the parts of shards 0..N−1, in K order.
std::vector<SweepRow> Assemble(const std::vector<SweepPart>& parts);

}  // namespace gyrophase::sweep
