#include "io/portrait_json.h"

#include <string>

namespace gyrophase {
namespace {

using nlohmann::json;

json Vector(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json Polyline(const std::vector<Eigen::Vector3d>& points) {
  json out = json::array();
  for (const Eigen::Vector3d& p : points) out.push_back(Vector(p));
  return out;
}

json Index(int i) { return i < 0 ? json(nullptr) : json(i); }

}  // namespace

json ToJson(const Orbit& o, bool with_points) {
  json out = {{"U", o.U},
              {"class", ToString(o.orbit_class)},
              {"family", o.family},
              {"around", o.around},
              {"period", o.period},
              {"mean_h", o.mean_h},
              {"mean_sigma_rate", o.mean_sigma_rate},
              {"h_changes_sign", o.h_changes_sign},
              {"h_range", {o.h_min, o.h_max}}};
  if (with_points) out["points"] = Polyline(o.points);
  return out;
}

json ToJson(const Portrait& p, bool with_points) {
  json Q = json::array();
  for (int i = 0; i < 3; ++i) Q.push_back({p.energy.Q(i, 0), p.energy.Q(i, 1), p.energy.Q(i, 2)});
  json energy = {{"Q", Q},
                 {"b", Vector(p.energy.b)},
                 {"L", p.energy.L},
                 {"gravity_moment", p.energy.gravity_moment},
                 {"d", Vector(p.energy.d)}};

  json equilibria = json::array();
  for (const Equilibrium& e : p.equilibria.equilibria) {
    equilibria.push_back({{"nx", e.n.x()},
                          {"ny", e.n.y()},
                          {"nz", e.n.z()},
                          {"U", e.U},
                          {"type", ToString(e.type)},
                          {"lambda", e.lambda},
                          {"curvature", {e.curvature[0], e.curvature[1]}}});
  }
  json circles = json::array();
  for (const EquilibriumCircle& c : p.equilibria.circles) {
    circles.push_back({{"axis", Vector(c.axis)},
                       {"height", c.height},
                       {"U", c.U},
                       {"type", ToString(c.type)},
                       {"lambda", c.lambda}});
  }
  json separatrices = json::array();
  for (const Separatrix& s : p.separatrices) {
    json branches = json::array();
    for (const SeparatrixBranch& b : s.branches) branches.push_back(Polyline(b.points));
    json separatrix = {{"saddle", s.saddle},
                       {"U", s.U},
                       {"kind", s.homoclinic ? "homoclinic" : "heteroclinic"},
                       {"to", Index(s.to)}};
    if (with_points) separatrix["branches"] = branches;
    separatrices.push_back(std::move(separatrix));
  }
  json families = json::array();
  for (const OrbitFamily& f : p.reeb_graph.families) {
    families.push_back({{"class", ToString(f.orbit_class)},
                        {"U_min", f.U_min},
                        {"U_max", f.U_max},
                        {"around", f.around},
                        {"lower", Index(f.lower)},
                        {"upper", Index(f.upper)}});
  }
  json orbits = json::array();
  for (const Orbit& o : p.orbits) orbits.push_back(ToJson(o, with_points));
  return {{"energy", energy},     {"equilibria", equilibria},
          {"circles", circles},   {"separatrices", separatrices},
          {"families", families}, {"critical_levels", p.reeb_graph.critical_levels},
          {"orbits", orbits}};
}

}  // namespace gyrophase
