#pragma once
// Machine-readable forms of a check result (check_result.h), for CI systems to show natively:
//   JUnitXml     JUnit XML: one <testsuite> (the manifest) of one <testcase> per case, a
//                failing case with a <failure> whose message is its status and whose text is
//                its details (check_summary.h Details) and the report's link when there is one;
//                the environment as properties. No timestamps or host names (reproducible).
//   SummaryJson  the same as JSON: {"manifest", "environment": {"key", "components"},
//                "environment_recorded", "nearest_environment", "passed", "failures",
//                "cases": [{"name", "kind", "status", "fails", "rule" (hash, tolerance, new
//                environment, or null when it fails), "pixel_hash", "perceptual_hash",
//                "accepted", "comparison": {...} or null, "notes"}], "report"}.
// Pure functions of the result; the CLI writes them (--junit FILE.xml, --summary FILE.json).

#include <nlohmann/json.hpp>
#include <string>

#include "regress/check_result.h"

namespace gyrophase::regress {

std::string JUnitXml(const CheckResult& result);
// The metrics of an image comparison: SummaryJson's and `hash --json`'s "comparison".
nlohmann::ordered_json ComparisonJson(const ImageComparison& comparison);
std::string SummaryJson(const CheckResult& result);

}  // namespace gyrophase::regress
