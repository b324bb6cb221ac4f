#pragma once
// JSON form of the spin-up analysis (the `gyrophase spinup --json` output) with its validity
// (io/validity_json.h, the "validity" object). Angles in radians, speeds in rad/s; an
// unbounded band ends at null. Each stationary speed has a "regime": its stability
// ("stable", "unstable", "semi-stable", also in "stable" and "stability"), or "invalid" where
// an axis of the suspension is unstable (then no "stable" and no "stability").

#include <nlohmann/json.hpp>

#include "model/validity.h"
#include "spinup/spinup_analysis.h"

namespace gyrophase {

nlohmann::json ToJson(const SpinUpAnalysis& analysis, const Validity& validity);

}  // namespace gyrophase
