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
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "dynamics/simulation.h"

namespace gyrophase {

inline constexpr std::array<std::string_view, 10> kTrajectoryColumns = {
    "t", "L", "omega", "rho", "sigma", "nx", "ny", "nz", "h", "U2"};

std::string TrajectoryCsv(const Trajectory& trajectory);

nlohmann::json TrajectoryJson(const Trajectory& trajectory, const SimulationOptions& options,
                              const std::string& scene_name);

}  // namespace gyrophase
