#pragma once
// Writers of `gyrophase validate` (dynamics/validation.h): the rows of both models side by side
// and their differences, as CSV and JSON. Units: t (s), L (N·m·s), angles (rad), n (unit,
// body axes); dL_rel is (L_full − L_averaged)/L_averaged, d_n the angle between the two n.
// Numbers in the shortest form that reads back to the same double.
//
// CSV: a header row of kValidationColumns, then one row per output time.
// JSON: {"scene", "settings": {...}, "statistics": {...}, "summary": {"full": {delta_L,
// delta_rho, delta_sigma}, "averaged": {...}, "max_rel_error_L", "max_error_rho",
// "max_error_sigma", "max_error_n"}, "units", "columns", "series": {column: [values]}}.

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "dynamics/validation.h"
#include "io/csv_sidecar.h"

namespace gyrophase {

// The CSV's columns with their units (the --csv sidecar, io/csv_sidecar.h).
std::vector<io::CsvField> ValidationCsvFields();

inline constexpr std::array<std::string_view, 19> kValidationColumns = {
    "t",         "L_full",      "L_averaged",     "dL_rel",      "rho_full", "rho_averaged",
    "d_rho",     "sigma_full",  "sigma_averaged", "d_sigma",     "nx_full",  "ny_full",
    "nz_full",   "nx_averaged", "ny_averaged",    "nz_averaged", "d_n",      "h_full",
    "h_averaged"};

struct ValidationRun {
  std::string scene;
  ValidationOptions options;
  ValidationResult result;
  Eigen::Vector3d unbalance_direction;  // d, body axes, unit (for h = n·d)
  double wall_seconds = 0.0;            // of the whole validation
};

std::string ValidationCsv(const ValidationRun& run);
nlohmann::ordered_json ValidationJson(const ValidationRun& run);

}  // namespace gyrophase
