#pragma once
// Writers of simulation results (dynamics/simulation.h): CSV and JSON, one row per output
// time. Columns (units): t (s), L (N·m·s), omega (rad/s, Ω = L/I0), rho (rad), sigma (rad,
// continuous), nx, ny, nz (the direction of L in body axes, as integrated), h (n·d), U2 (J).
// Angles are in radians. Numbers are written in the shortest form that reads back to the
// same double (std::to_chars), so no precision is lost.
//
// CSV: a header row `t,L,omega,rho,sigma,nx,ny,nz,h,U2`, then the rows; nothing else, so
// pandas.read_csv, numpy.genfromtxt(names=True, delimiter=',') and gnuplot
// (set datafile separator ','; columnheader) read it as is.
// JSON: {"scene", "integrator": {...}, "termination": {...}, "statistics": {...},
// "section_times" (with a section), "units": {column: unit}, "columns": [...], "series": {column:
// [values]}}; pandas.DataFrame(json["series"]) gives the table.

#include <array>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "dynamics/simulation.h"
#include "io/atomic_output.h"
#include "io/csv_sidecar.h"

namespace gyrophase {

// The CSV's columns with their units and meaning (the --csv sidecar, io/csv_sidecar.h).
std::vector<io::CsvField> TrajectoryCsvFields();

inline constexpr std::array<std::string_view, 10> kTrajectoryColumns = {
    "t", "L", "omega", "rho", "sigma", "nx", "ny", "nz", "h", "U2"};

// `value` in the shortest form that reads back to the same double (std::to_chars).
void AppendShortest(std::string& out, double value);

std::string TrajectoryCsv(const Trajectory& trajectory);

// The same CSV written as the rows are computed (Simulate's sink overload), so that memory
// stays flat for 10^7 rows: the header at construction, Append per row (buffered, written in
// blocks of kCsvBlockBytes), Finish at the end. A file target is written to a temporary file
// and renamed by Finish (io/atomic_output.h): destroyed unfinished, it leaves no file. "-" is
// standard output. Throws InputError naming the target when it cannot be written.
inline constexpr std::size_t kCsvBlockBytes = std::size_t{1} << 20;

class TrajectoryCsvStream {
 public:
  explicit TrajectoryCsvStream(const std::string& target);
  TrajectoryCsvStream(const TrajectoryCsvStream&) = delete;
  TrajectoryCsvStream& operator=(const TrajectoryCsvStream&) = delete;
  ~TrajectoryCsvStream();
  void Append(const TrajectorySample& sample);
  void Finish();

 private:
  void Flush();
  std::string target_;
  std::unique_ptr<AtomicFile> file_;  // null for "-"
  std::FILE* out_ = nullptr;
  std::string buffer_;
};

nlohmann::json TrajectoryJson(const Trajectory& trajectory, const SimulationOptions& options,
                              const std::string& scene_name);

}  // namespace gyrophase
