#pragma once
// A study written down: the [sweep] table of a scene file, and a --points CSV.
//
// [sweep] (read by gyrophase sweep; the other commands ignore it):
//   vary = ["KEY=SPEC", …]      the --vary axes (sweep_axis.h), in grid order
//   points = "FILE.csv"         or a point list, relative to the scene file's folder and
//                               inside its tree (io/contained_path.h)
//   compute = ["speeds", …]     the --compute quantities
//   refine = "topology"         --refine, with refine_tolerance = 1e-6 (--refine-tolerance)
//   drift_from = [[x, y, z], …] --drift-from start points
// The command line's options, where given, replace the table's.
//
// Points CSV: a header of scene keys, then one point per line, each cell one TOML value (a
// number, or a quoted CSV cell holding a "string" or an [array]); blank lines are skipped.
// At most kMaxPointsFileBytes, kMaxPointColumns columns and kMaxSweepPoints points.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sweep/sweep_request.h"

namespace gyrophase::sweep {

inline constexpr std::uintmax_t kMaxPointsFileBytes = std::uintmax_t{64} << 20;  // 64 MiB
inline constexpr std::size_t kMaxPointColumns = 64;

struct SweepTableSpec {
  std::vector<SweepAxis> vary;
  std::optional<std::string> points;  // the path as written
  std::string points_origin;          // FILE:LINE:COLUMN of it
  std::vector<SweepQuantity> compute;
  std::optional<SweepQuantity> refine;
  std::optional<double> refine_tolerance;
  std::vector<Eigen::Vector3d> drift_from;
};

// The [sweep] table of the scene text (nullopt when it has none). `source` names the file in
// messages; malformed entries are InputErrors naming FILE:LINE:COLUMN, the key and the value.
std::optional<SweepTableSpec> ReadSweepTable(std::string_view text, const std::string& source);

// The point list of a CSV as list axes (sweep_request.h, list = true); `file` names it in
// messages ("FILE:LINE: …").
std::vector<SweepAxis> ParsePoints(std::string_view csv, const std::string& file);

}  // namespace gyrophase::sweep
