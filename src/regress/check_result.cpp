#include "regress/check_result.h"

#include <algorithm>

namespace gyrophase::regress {

const char* ToString(CaseStatus status) {
  switch (status) {
    case CaseStatus::kMatch:
      return "match";
    case CaseStatus::kMismatch:
      return "mismatch";
    case CaseStatus::kNoBaseline:
      return "no baseline";
    case CaseStatus::kWithinTolerance:
      return "within tolerance";
  }
  return "?";
}

bool CheckResult::Fails(const CaseOutcome& c) const {
  if (update) return false;
  return c.status == CaseStatus::kMismatch ||
         (c.status == CaseStatus::kNoBaseline && !allow_new_environment);
}

std::size_t CheckResult::Failures() const {
  return static_cast<std::size_t>(
      std::count_if(cases.begin(), cases.end(), [&](const CaseOutcome& c) { return Fails(c); }));
}

}  // namespace gyrophase::regress
