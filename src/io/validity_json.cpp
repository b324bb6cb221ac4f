#include "io/validity_json.h"

#include <cmath>
#include <string>

namespace gyrophase {

nlohmann::json ToJson(const Validity& v) {
  using nlohmann::json;
  json j = {{"valid", v.AllOk()},
            {"suspension_used", v.suspension_used},
            {"suspension_holds", v.SuspensionHolds()}};
  if (v.suspension_used) {
    const char* axes[] = {"x", "y", "z"};
    json stable = json::object(), verdicts = json::object(), margins = json::object();
    for (size_t i = 0; i < 3; ++i) {
      stable[axes[i]] = v.closed_loop[i].stable;
      verdicts[axes[i]] = std::string(ToString(v.closed_loop[i].verdict));
      margins[axes[i]] = v.closed_loop[i].margin;
    }
    j["suspension_stable"] = stable;
    j["verdicts"] = verdicts;
    j["margins"] = margins;
  }
  if (v.omega) j["omega"] = *v.omega;
  json averaging = json::object();
  for (const AveragingCheck& c : v.checks) {
    json entry = {{"value", std::isfinite(c.value) ? json(c.value) : json(nullptr)},
                  {"bound", c.bound},
                  {"ok", c.ok}};
    if (c.quantity == AveragingQuantity::kSuspensionBandwidth && v.modulation_rate)
      entry["modulation_rate"] = *v.modulation_rate;
    averaging[std::string(ToString(c.quantity))] = entry;
  }
  j["averaging"] = averaging;
  return j;
}

}  // namespace gyrophase
