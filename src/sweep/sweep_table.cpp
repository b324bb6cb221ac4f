#include "sweep/sweep_table.h"

#include <stdexcept>

namespace gyrophase::sweep {

void SweepColumns::Add(std::string name, std::string unit, std::string description) {
  index_.emplace(name, columns_.size());
  columns_.push_back({std::move(name), std::move(unit), std::move(description)});
}

std::size_t SweepColumns::Index(std::string_view name) const {
  const auto it = index_.find(name);
  if (it == index_.end())
    throw std::logic_error("sweep table: no column '" + std::string(name) + "'");
  return it->second;
}

SweepColumns::SweepColumns(const SweepRequest& request) {
  Add("point", "",
      "index of the point: row-major over the grid (first key slowest) or the row "
      "of the point list, from 0; empty on a boundary row");
  for (const SweepAxis& a : request.axes)
    Add(a.key, "as the scene key", "the value of scene key " + a.key);
  Add("result", "",
      "what the row reports: closed_loop, speeds, topology, drift, validate, boundary");
  Add("status", "", "ok, or error where the quantity is not defined at the point (see message)");
  Add("message", "", "why the quantity is not defined (status error); empty when ok");
  if (request.refine) {
    Add("boundary_key", "", "boundary row: the key bisected between two neighbouring points");
    Add("boundary_width", "as the scene key",
        "boundary row: the width of the final bracket; the row's value of boundary_key is its "
        "midpoint");
    Add("lower_signature", "", "boundary row: the signature at the bracket's lower end");
    Add("upper_signature", "", "boundary row: the signature at the bracket's upper end");
  }
  if (request.Computes(SweepQuantity::kClosedLoop)) {
    Add("axis", "", "closed_loop: the suspension axis, x, y or z (ξ1, ξ2, ξ3)");
    Add("verdict", "", "closed_loop: stable, marginal or unstable");
    Add("margin", "1/s", "closed_loop: the largest real part of a closed-loop pole");
    Add("poles", "", "closed_loop: the number of closed-loop poles");
  }
  if (request.Computes(SweepQuantity::kSpeeds)) {
    Add("speeds", "", "speeds: the number of stationary speeds at the point");
    Add("stable_speeds", "", "speeds: how many of them are stable");
    Add("suspension_holds", "", "speeds: no axis of the suspension is unstable");
    Add("speed", "", "speeds: index of the speed, ascending, from 0; empty where there is none");
    Add("omega", "rad/s", "speeds: the stationary speed Ω (a positive zero of Im N1(jΩ))");
    Add("stability", "",
        "speeds: stable, unstable or semi-stable; invalid where the suspension does not hold the "
        "rotor");
    Add("multiplicity", "", "speeds: multiplicity of the zero (1: simple)");
    Add("slope", "N/m per rad/s", "speeds: d Im N1/dΩ at the zero (0 when multiple)");
    Add("regime_valid", "",
        "speeds: every validity check of the averaged model holds at this speed (docs/model.md "
        "§6)");
  }
  if (request.Computes(SweepQuantity::kTopology)) {
    Add("signature", "",
        "topology: <centres>c<saddles>s, then -hom / -het / -mix (separatrices homoclinic, "
        "heteroclinic, both), -seam when a seam family exists, -<k>circ for circles of "
        "equilibria");
    Add("minima", "", "topology: isolated minima of U2 on the sphere");
    Add("maxima", "", "topology: isolated maxima of U2");
    Add("saddles", "", "topology: saddles of U2");
    Add("circles", "", "topology: circles of equilibria");
    Add("homoclinic", "", "topology: saddles whose separatrix returns to them (figure-eight)");
    Add("heteroclinic", "", "topology: saddles whose separatrix runs to another saddle");
    Add("centre_families", "", "topology: families of orbits of class centre (\"2\")");
    Add("seam_families", "", "topology: families of orbits of class seam (\"3\")");
  }
  if (request.Computes(SweepQuantity::kDrift)) {
    Add("start", "", "drift: index of the start point, from 0");
    Add("nx", "1", "drift: start point n0 (normalised), body axis x");
    Add("ny", "1", "drift: start point n0, body axis y");
    Add("nz", "1", "drift: start point n0, body axis z");
    Add("start_kind", "", "drift: orbit, equilibrium, centre or separatrix");
    Add("orbit_class", "", "drift: center or seam (an orbit start)");
    Add("period", "s", "drift: the period of the orbit (the small-orbit limit next to a centre)");
    Add("mean_sigma_rate", "rad/s", "drift: the mean σ rate ⟨σ'⟩ = −(M g e / L)⟨h⟩");
    Add("periodic_amplitude", "rad", "drift: peak to peak of σ's periodic part over one period");
  }
  if (request.Computes(SweepQuantity::kValidate)) {
    Add("max_rel_error_L", "1", "validate: max |L_full − L_avg| / L_avg over the rows");
    Add("max_error_rho", "rad", "validate: max |ρ_full − ρ_avg|");
    Add("max_error_sigma", "rad", "validate: max |σ_full − σ_avg|");
    Add("max_error_n", "rad", "validate: max angle between the two n");
    Add("full_delta_sigma", "rad", "validate: change of σ over [settle, t_end], un-averaged");
    Add("averaged_delta_sigma", "rad", "validate: the same, averaged");
  }
}

std::string CsvCell(const SweepCell& cell) {
  struct Visitor {
    std::string operator()(std::monostate) const { return {}; }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return ShortestDecimal(d); }
    std::string operator()(const std::string& s) const {
      if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
      std::string out = "\"";
      for (char c : s) {
        if (c == '"') out += '"';
        out += c;
      }
      return out + "\"";
    }
  };
  return std::visit(Visitor{}, cell);
}

}  // namespace gyrophase::sweep
