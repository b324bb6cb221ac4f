#pragma once
// The sweep's result: one tidy, long-format table (one row per point and result item: per axis
// of closed_loop, per stationary speed, per drift start; one per point for topology and
// validate; one per located boundary of --refine), with every varied key as a column. The
// columns a request has are fixed by it (SweepColumns), in this order:
//   point       index of the point (row-major over the grid, or the list's row), 0-based;
//               empty on a boundary row
//   KEY…        the value of each varied key (numbers as numbers, other values as TOML text)
//   result      closed_loop | speeds | topology | drift | validate | boundary
//   status      ok | error (a point where the quantity is not defined: message says why)
//   message     empty when ok
//   then the columns of each computed quantity (sweep_evaluate.h) and of --refine.
// Each column has its unit ("" for none) and a description, written to the JSON output.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sweep/sweep_request.h"

namespace gyrophase::sweep {

using SweepCell = std::variant<std::monostate, bool, std::int64_t, double, std::string>;
using SweepRow = std::vector<SweepCell>;

struct SweepColumn {
  std::string name;
  std::string unit;
  std::string description;
};

// The columns of the request's table, with a lookup by name.
class SweepColumns {
 public:
  explicit SweepColumns(const SweepRequest& request);
  const std::vector<SweepColumn>& All() const { return columns_; }
  std::size_t Index(std::string_view name) const;  // std::logic_error if absent
  // A row of empty cells.
  SweepRow EmptyRow() const { return SweepRow(columns_.size()); }
  void Set(SweepRow& row, std::string_view name, SweepCell cell) const {
    row[Index(name)] = std::move(cell);
  }

 private:
  void Add(std::string name, std::string unit, std::string description);
  std::vector<SweepColumn> columns_;
  std::map<std::string, std::size_t, std::less<>> index_;
};

// A cell as CSV writes it: empty, true/false, the integer, the shortest round-trip decimal
// (inf, -inf, nan), or the string (quoted when it holds a comma, quote or line break).
std::string CsvCell(const SweepCell& cell);

}  // namespace gyrophase::sweep
