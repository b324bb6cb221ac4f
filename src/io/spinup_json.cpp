#include "io/spinup_json.h"

#include <cmath>

#include "io/validity_json.h"

namespace gyrophase {

nlohmann::json ToJson(const SpinUpAnalysis& a, const Validity& validity) {
  using nlohmann::json;
  json closed_loop = json::object();
  const char* axes[] = {"x", "y", "z"};
  for (size_t i = 0; i < 3; ++i) {
    const ClosedLoopStability& s = a.closed_loop[i];
    json poles = json::array();
    for (const auto& p : s.poles) poles.push_back({{"re", p.real()}, {"im", p.imag()}});
    closed_loop[axes[i]] = {{"stable", s.stable},
                            {"verdict", std::string(ToString(s.verdict))},
                            {"poles", poles},
                            {"margin", s.margin}};
  }
  // Where the suspension does not hold the rotor, a zero of Im N1 is no regime of the rotor:
  // it gets no stability verdict (docs/model.md §6).
  const bool holds = validity.SuspensionHolds();
  json speeds = json::array();
  for (const auto& s : a.speeds) {
    json speed = {{"omega", s.omega},
                  {"regime", holds ? std::string(ToString(s.stability)) : "invalid"},
                  {"multiplicity", s.multiplicity},
                  {"interval", {s.lower, s.upper}},
                  {"slope", s.slope}};
    if (holds) {
      speed["stable"] = s.stable;
      speed["stability"] = std::string(ToString(s.stability));
    }
    speeds.push_back(speed);
  }
  json bands = json::array();
  for (const auto& b : a.bands)
    bands.push_back({{"from", b.from},
                     {"to", std::isinf(b.to) ? json(nullptr) : json(b.to)},
                     {"effect", std::string(ToString(b.effect))}});
  json closed_forms = json::array();
  for (const auto& c : a.closed_forms)
    closed_forms.push_back(
        {{"formula", c.formula}, {"omega", c.omega}, {"approximate", c.approximate}});
  return {{"rho", a.options.rho},
          {"sigma", a.options.sigma},
          {"isotropic", a.isotropic},
          {"torque_vanishes", a.torque_vanishes},
          {"closed_loop", closed_loop},
          {"stationary_speeds", speeds},
          {"bands", bands},
          {"closed_forms", closed_forms},
          {"validity", ToJson(validity)}};
}

}  // namespace gyrophase
