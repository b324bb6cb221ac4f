#pragma once
// The orbits of a portrait as one long-format CSV table (gyrophase portrait --csv): one row
// per polyline point, columns
//   orbit   index of the orbit (as in the JSON's "orbits"), from 0
//   family  its family in the Reeb graph
//   class   center or seam
//   s       arc length along the orbit from its start point, rad
//   t       time from the start point, s: ∫ ds / |n'| along the polyline (the midpoint rule
//           per segment, n' = Energy::Velocity at the segment's normalised midpoint), scaled
//           so that the closing point is at the orbit's period (the tracer's, to ~1e-13): the
//           rule's error, ~2e-4 relative on the default scene, is spread along the orbit
//   nx, ny, nz  the point (body axes)
//   h       n · d
// with its sidecar fields (io/csv_sidecar.h).

#include <string>
#include <vector>

#include "io/csv_sidecar.h"
#include "portrait/portrait.h"

namespace gyrophase::io {

std::string OrbitsCsv(const Portrait& portrait);
std::vector<CsvField> OrbitsCsvFields();

}  // namespace gyrophase::io
