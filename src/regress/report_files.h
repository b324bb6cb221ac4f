#pragma once
// The report directory of a check (layout in check.h): for every evaluated case that does not
// match, <case>/new.png, and when it was compared with a golden image golden.png, diff.png and
// (for a small changed region) zoom-new.png, zoom-golden.png, zoom-diff.png, then
// <case>/metrics.txt (Details, check_summary.h); last index.html (html_report.h), which lists
// only this run's cases. Creates the directories; writes each file atomically and leaves other
// files in the directory alone. Sets result.report_index.
//
// Failure: InputError when a directory or file cannot be written.

#include <filesystem>
#include <vector>

#include "regress/case_evaluation.h"
#include "regress/check_result.h"

namespace gyrophase::regress {

// `cases[i]` is the evaluation of `result.cases[i]`.
void WriteReport(const std::filesystem::path& report_dir, const std::vector<EvaluatedCase>& cases,
                 CheckResult& result);

}  // namespace gyrophase::regress
