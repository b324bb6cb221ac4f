#pragma once
// JSON form of the validity assessment (model/validity.h), the top-level "validity" object of
// every physics command's JSON:
//   {"valid": bool (nothing to warn about), "suspension_used": bool,
//    "suspension_holds": bool (no axis unstable),
//    "suspension_stable": {"x": bool, "y": bool, "z": bool},   (when the suspension is used)
//    "verdicts": {"x": "stable" | "marginally stable" | "unstable", ...},
//    "margins": {"x": largest Re of a pole (1/s), ...},
//    "omega": Ω (rad/s) of the checks,                          (when there is one)
//    "averaging": {"inertia_splitting": {"value", "bound", "ok"}, "nutation_rate": ...,
//                  "precession_rate", "spin_up_rate",
//                  "suspension_bandwidth": {..., "modulation_rate": ν (rad/s)}}}
// Axes x, y, z are the suspension axes ξ1, ξ2, ξ3 (as in spinup's "closed_loop"). A check's
// "value" is null only where it is infinite (a closed-loop pole on the band Ω ± ν).

#include <nlohmann/json.hpp>

#include "model/validity.h"

namespace gyrophase {

nlohmann::json ToJson(const Validity& validity);

}  // namespace gyrophase
