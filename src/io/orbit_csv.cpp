#include "io/orbit_csv.h"

#include <vector>

#include "io/trajectory_output.h"

namespace gyrophase::io {

std::string OrbitsCsv(const Portrait& p) {
  std::string out = "orbit,family,class,s,t,nx,ny,nz,h\n";
  const Energy& energy = p.energy;
  for (std::size_t k = 0; k < p.orbits.size(); ++k) {
    const Orbit& o = p.orbits[k];
    const std::string head =
        std::to_string(k) + "," + std::to_string(o.family) + "," + ToString(o.orbit_class) + ",";
    // The times along the polyline, then scaled so that the closing point is at the period.
    std::vector<double> times(o.points.size(), 0.0);
    for (std::size_t i = 1; i < o.points.size(); ++i) {
      const Eigen::Vector3d& a = o.points[i - 1];
      const double speed = energy.Velocity((a + o.points[i]).normalized()).norm();
      times[i] = times[i - 1] + (speed > 0.0 ? (o.points[i] - a).norm() / speed : 0.0);
    }
    const double scale = times.back() > 0.0 ? o.period / times.back() : 1.0;
    double s = 0.0;
    for (std::size_t i = 0; i < o.points.size(); ++i) {
      const Eigen::Vector3d& n = o.points[i];
      if (i > 0) s += (n - o.points[i - 1]).norm();
      const double t = times[i] * scale;
      out += head;
      AppendShortest(out, s);
      out += ',';
      AppendShortest(out, t);
      for (double x : {n.x(), n.y(), n.z(), n.dot(energy.d)}) {
        out += ',';
        AppendShortest(out, x);
      }
      out += '\n';
    }
  }
  return out;
}

std::vector<CsvField> OrbitsCsvFields() {
  return {{"orbit", "integer", "", "index of the orbit (the JSON's orbits), from 0"},
          {"family", "integer", "", "its family in the Reeb graph"},
          {"class", "string", "", "center or seam"},
          {"s", "number", "rad", "arc length from the orbit's start point"},
          {"t", "number", "s",
           "time from the start point, ∫ ds / |n'| along the polyline, scaled to end at the "
           "period"},
          {"nx", "number", "1", "the point n, body axis x"},
          {"ny", "number", "1", "the point n, body axis y"},
          {"nz", "number", "1", "the point n, body axis z"},
          {"h", "number", "1", "n · d, d the unbalance direction"}};
}

}  // namespace gyrophase::io
