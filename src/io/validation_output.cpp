#include "io/validation_output.h"

#include <cmath>
#include <vector>

#include "io/trajectory_output.h"

namespace gyrophase {
namespace {

double Angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

std::array<double, kValidationColumns.size()> Row(const ValidationRun& run,
                                                  const ValidationRow& r) {
  const SlowObservation &f = r.full, &a = r.averaged;
  const Eigen::Vector3d& d = run.unbalance_direction;
  return {r.t,           f.L,     a.L,     (f.L - a.L) / a.L, f.rho,           a.rho,
          f.rho - a.rho, f.sigma, a.sigma, f.sigma - a.sigma, f.n.x(),         f.n.y(),
          f.n.z(),       a.n.x(), a.n.y(), a.n.z(),           Angle(f.n, a.n), f.n.dot(d),
          a.n.dot(d)};
}

std::string_view Unit(std::string_view column) {
  if (column == "t") return "s";
  if (column.substr(0, 2) == "L_") return "N m s";
  if (column == "dL_rel" || column.substr(0, 1) == "n" || column.substr(0, 2) == "h_") return "1";
  return "rad";
}

nlohmann::ordered_json Changes(const ModelChanges& c) {
  return {{"delta_L", c.delta_L}, {"delta_rho", c.delta_rho}, {"delta_sigma", c.delta_sigma}};
}

}  // namespace

std::vector<io::CsvField> ValidationCsvFields() {
  std::vector<io::CsvField> fields;
  for (std::string_view c : kValidationColumns)
    fields.push_back({std::string(c), "number", std::string(Unit(c)),
                      "gyrophase validate --csv (README): _full un-averaged, _averaged averaged, "
                      "d_ their difference"});
  return fields;
}

std::string ValidationCsv(const ValidationRun& run) {
  std::string out;
  for (std::size_t i = 0; i < kValidationColumns.size(); ++i)
    out.append(i ? "," : "").append(kValidationColumns[i]);
  out += "\n";
  for (const ValidationRow& r : run.result.rows) {
    const auto row = Row(run, r);
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out += ",";
      AppendShortest(out, row[i]);
    }
    out += "\n";
  }
  return out;
}

nlohmann::ordered_json ValidationJson(const ValidationRun& run) {
  const ValidationResult& r = run.result;
  nlohmann::ordered_json j;
  j["scene"] = run.scene;
  j["settings"] = {{"t_end", run.options.t_end},
                   {"settle", r.settle},
                   {"window_spin_periods", run.options.window},
                   {"spin_period", r.spin_period},
                   {"spin_phase", run.options.spin_phase},
                   {"rtol", run.options.rtol},
                   {"method", std::string(ToString(r.method))},
                   {"estimator",
                    {{"degree", run.options.estimator.degree},
                     {"harmonics", run.options.estimator.harmonics},
                     {"samples_per_spin_period", run.options.samples_per_period}}}};
  j["statistics"] = {{"full_steps", r.full_statistics.steps},
                     {"full_rhs_evaluations", r.full_statistics.rhs_evaluations},
                     {"averaged_steps", r.averaged_statistics.steps},
                     {"wall_time_s", run.wall_seconds}};
  j["summary"] = {{"full", Changes(r.full)},
                  {"averaged", Changes(r.averaged)},
                  {"max_rel_error_L", r.max_rel_error_L},
                  {"max_error_rho", r.max_error_rho},
                  {"max_error_sigma", r.max_error_sigma},
                  {"max_error_n", r.max_error_n}};
  nlohmann::ordered_json units, columns = nlohmann::ordered_json::array(), series;
  for (std::string_view c : kValidationColumns) {
    units[std::string(c)] = Unit(c);
    columns.push_back(c);
    series[std::string(c)] = nlohmann::ordered_json::array();
  }
  for (const ValidationRow& row : r.rows) {
    const auto values = Row(run, row);
    for (std::size_t i = 0; i < values.size(); ++i)
      series[std::string(kValidationColumns[i])].push_back(values[i]);
  }
  j["units"] = units;
  j["columns"] = columns;
  j["series"] = series;
  return j;
}

}  // namespace gyrophase
