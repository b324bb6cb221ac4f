#include "model/stability.h"

#include <cmath>
#include <limits>

namespace gyrophase {

std::string_view ToString(StabilityVerdict verdict) {
  switch (verdict) {
    case StabilityVerdict::kStable:
      return "stable";
    case StabilityVerdict::kMarginal:
      return "marginally stable";
    case StabilityVerdict::kUnstable:
      return "unstable";
  }
  return "?";
}

ClosedLoopStability AnalyzeClosedLoop(const Channel& channel) {
  ClosedLoopStability s;
  s.poles = channel.Characteristic().Roots();
  s.margin = -std::numeric_limits<double>::infinity();
  bool right = false, on_axis = false;
  for (const auto& pole : s.poles) {
    s.margin = std::max(s.margin, pole.real());
    if (std::abs(pole.real()) <= 64 * std::numeric_limits<double>::epsilon() * std::abs(pole))
      on_axis = true;
    else if (pole.real() > 0)
      right = true;
  }
  s.verdict = right     ? StabilityVerdict::kUnstable
              : on_axis ? StabilityVerdict::kMarginal
                        : StabilityVerdict::kStable;
  s.stable = s.verdict == StabilityVerdict::kStable;
  return s;
}

}  // namespace gyrophase
