#pragma once
// JSON form of the spin-up analysis (the `gyrophase spinup --json` output). Angles in
// radians, speeds in rad/s; an unbounded band ends at null.

#include <nlohmann/json.hpp>

#include "spinup/spinup_analysis.h"

namespace gyrophase {

nlohmann::json ToJson(const SpinUpAnalysis& analysis);

}  // namespace gyrophase
