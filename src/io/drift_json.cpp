#include "io/drift_json.h"

#include "io/portrait_json.h"

namespace gyrophase {
namespace {

using nlohmann::json;

template <typename T>
json OrNull(const std::optional<T>& value) {
  return value ? json(*value) : json(nullptr);
}

}  // namespace

json ToJson(const OrbitDrift& drift, double sigma0,
            const std::optional<DriftPrediction>& prediction, const EnergyCoefficients& c,
            const std::optional<double>& omega, const std::vector<std::string>& overrides) {
  json regime = {{"omega", OrNull(omega)},
                 {"portrait_overrides", overrides},
                 {"kinetic_moment", c.kinetic_moment},
                 {"gravity_moment", c.gravity_moment},
                 {"cos_rho", c.cos_rho},
                 {"suspension_term", c.suspension_term}};
  json saddles = json::array();
  for (const OrbitDrift::SaddleLimit& s : drift.saddles)
    saddles.push_back({{"index", s.index},
                       {"nx", s.n.x()},
                       {"ny", s.n.y()},
                       {"nz", s.n.z()},
                       {"h", s.h},
                       {"sigma_rate", s.sigma_rate}});
  json out = {{"units",
               {{"time", "s"},
                {"angle", "rad"},
                {"sigma_rate", "rad/s"},
                {"kinetic_moment", "N m s"},
                {"gravity_moment", "N m"},
                {"suspension_term", "N m"},
                {"U", "J"},
                {"omega", "rad/s"}}},
              {"regime", regime},
              {"start",
               {{"nx", drift.n0.x()},
                {"ny", drift.n0.y()},
                {"nz", drift.n0.z()},
                {"h", drift.h0},
                {"sigma", sigma0}}},
              {"kind", ToString(drift.start)},
              {"orbit", drift.orbit ? ToJson(*drift.orbit, false) : json(nullptr)},
              {"period", OrNull(drift.period)},
              {"centre", drift.centre >= 0 ? json(drift.centre) : json(nullptr)},
              {"mean_sigma_rate", OrNull(drift.mean_sigma_rate)},
              {"periodic",
               {{"min", drift.periodic_min},
                {"max", drift.periodic_max},
                {"peak_to_peak", drift.PeriodicAmplitude()}}},
              {"saddles", saddles}};
  if (prediction) {
    out["prediction"] = {{"t_end", prediction->t},     {"phase", prediction->phase},
                         {"sigma", prediction->sigma}, {"periodic", prediction->periodic},
                         {"nx", prediction->n.x()},    {"ny", prediction->n.y()},
                         {"nz", prediction->n.z()}};
  } else {
    out["prediction"] = nullptr;
  }
  return out;
}

}  // namespace gyrophase
