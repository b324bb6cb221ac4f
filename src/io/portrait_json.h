#pragma once
// JSON form of the phase portrait (`gyrophase portrait --json`) and of one orbit
// (`gyrophase orbit --json`). Vectors in body axes, angles in radians, times in the time unit of
// L (s for SI scenes). Indices in "around", "saddle", "to", "lower", "upper" refer to the
// "equilibria" array, sorted by U; null stands for "none" (and for a circle of equilibria as a
// family's bound).

#include <nlohmann/json.hpp>

#include "portrait/portrait.h"

namespace gyrophase {

nlohmann::json ToJson(const Portrait& portrait, bool with_points = true);
// One orbit; its polyline only when `with_points`.
nlohmann::json ToJson(const Orbit& orbit, bool with_points);

}  // namespace gyrophase
