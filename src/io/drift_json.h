#pragma once
// JSON form of the long-run σ drift (`gyrophase drift --json`, portrait/orbit_drift.h): the
// regime's coefficients, the start, the orbit (as `gyrophase orbit --json`, without points), the
// mean σ rate, the periodic part's extremes and the prediction at t_end. Units: SI (s, rad,
// rad/s, N·m·s, N·m), vectors in body axes; null where a quantity does not exist (the orbit and
// period of an equilibrium or separatrix, the centre of a start that is no centre, the mean rate and the prediction on a separatrix, the
// speed of a regime stated by [portrait] overrides, the prediction without --t-end).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "model/energy.h"
#include "portrait/orbit_drift.h"

namespace gyrophase {

// `omega`: the stationary speed the coefficients were taken at (rad/s), if any; `overrides`:
// the [portrait] keys that set coefficients.
// `sigma0`: σ at t = 0 (rad).
nlohmann::json ToJson(const OrbitDrift& drift, double sigma0,
                      const std::optional<DriftPrediction>& prediction,
                      const EnergyCoefficients& coefficients, const std::optional<double>& omega,
                      const std::vector<std::string>& overrides);

}  // namespace gyrophase
