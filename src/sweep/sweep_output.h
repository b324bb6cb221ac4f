#pragma once
// The sweep's outputs as text: the table as CSV and as JSON, and a shard's part (the JSON that
// `gyrophase sweep --shard K/N` writes and `gyrophase sweep-merge` reads).
//
// CSV: a header of the column names (sweep_table.h), then one line per row; nothing else (a
// plain table for pd.read_csv). JSON:
//   {"provenance": {"gyrophase", "scene", "scene_sha256", "set", "request_hash", "request"},
//    "columns": [{"name", "unit", "description"}, …],
//    "rows": [[cell, …], …]}        # pd.DataFrame(d["rows"], columns=[c["name"] for c in …])
// with cells null (empty), true/false, integers, numbers, strings; a non-finite number is the
// string "inf", "-inf" or "nan" (JSON has no such numbers), as in the CSV. "request" is the
// canonical request (sweep_request.h), whose SHA-256 is "request_hash".
// A part: {"format": "gyrophase sweep part", "provenance", "columns", "shard": {"index",
// "count", "first_point", "end_point"}, "point_rows", "boundary_rows", "content_sha256"}, the
// last the SHA-256 of the part's JSON text without it: a part that does not match is damaged.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sweep/sweep_run.h"
#include "sweep/sweep_table.h"

namespace gyrophase::sweep {

inline constexpr std::uintmax_t kMaxPartFileBytes = std::uintmax_t{2} << 30;  // 2 GiB

struct SweepProvenance {
  std::string version;  // of gyrophase
  std::string scene;    // the base scene's name (with its --set)
  std::string scene_sha256;
  std::vector<std::string> overrides;
  std::string request_hash;
  std::string request;  // the canonical request, JSON text
};

std::string SweepCsv(const std::vector<SweepColumn>& columns, const std::vector<SweepRow>& rows);
std::string SweepJson(const std::vector<SweepColumn>& columns, const std::vector<SweepRow>& rows,
                      const SweepProvenance& provenance);

// The sidecar FILE.csv.json of a CSV table (io/csv_sidecar.h): each column's type (that of
// its first non-empty cell: integer, number, boolean, string; "any" when every cell is empty),
// unit and description, and the provenance as in the JSON.
std::string SweepCsvSidecar(const std::string& csv_path, const std::vector<SweepColumn>& columns,
                            const std::vector<SweepRow>& rows, const SweepProvenance& provenance);

std::string PartJson(const std::vector<SweepColumn>& columns, const SweepPart& part,
                     const SweepProvenance& provenance);

struct ParsedPart {
  SweepPart part;
  SweepProvenance provenance;
  std::vector<SweepColumn> columns;
};
// Parses a part; `file` names it in messages. Throws InputError for anything but an intact part
// ("FILE: not a gyrophase sweep part: …; allowed: a part written by gyrophase sweep --shard").
ParsedPart ParsePart(std::string_view text, const std::string& file);

}  // namespace gyrophase::sweep
