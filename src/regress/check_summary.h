#pragma once
// The text of a check result (check_result.h): the terminal summary `gyrophase check` prints,
// the details of one case (metrics.txt and the HTML report), and the count of failures used
// in both. Pure functions of the result; they write nothing.

#include <cstddef>
#include <string>

#include "regress/check_result.h"

namespace gyrophase::regress {

// "all 4 cases pass", "the case passes", "1 of 4 cases fails", "2 of 4 cases fail", "the case
// fails": for summaries and report titles.
std::string CountOfFailures(std::size_t failed, std::size_t total);

// Several lines on one case: its status, hashes, metrics and notes (for reports).
std::string Details(const CaseOutcome& outcome);

// The terminal summary: one line per case, the environment, what to do next.
std::string Summary(const CheckResult& result);

}  // namespace gyrophase::regress
