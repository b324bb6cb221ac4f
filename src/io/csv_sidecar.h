#pragma once
// The sidecar of a CSV output: FILE.csv stays a plain table (pd.read_csv), and FILE.csv.json
// describes it in the manner of a frictionless tabular data resource:
//   {"profile": "tabular-data-resource", "path": "FILE.csv" (its file name), "format": "csv",
//    "schema": {"fields": [{"name", "type": "number" | "string" | "integer" | "boolean",
//                           "unit", "description"}, ...]},
//    "provenance": {...}}      (the command's provenance object, cli/provenance.h)

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace gyrophase::io {

struct CsvField {
  std::string name;
  std::string type = "number";
  std::string unit;
  std::string description;
};

// The sidecar's text (two-space indented JSON and a final line break).
std::string CsvSidecar(std::string_view csv_path, const std::vector<CsvField>& fields,
                       const nlohmann::json& provenance);

// The sidecar's path: CSV_PATH + ".json".
inline std::string CsvSidecarPath(const std::string& csv_path) { return csv_path + ".json"; }

}  // namespace gyrophase::io
