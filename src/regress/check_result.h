#pragma once
// What a check found (check.h): per case, its status against the baselines of the current
// rendering environment and the hashes, metrics and notes behind it; for the run, the
// environment, the nearest recorded one when it has no baseline, and whether the check passes.
// RunCheck fills it; the summary (check_summary.h), the HTML report and the CLI read it.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "regress/environment_key.h"
#include "regress/image_comparison.h"

namespace gyrophase::regress {

enum class CaseStatus { kMatch, kMismatch, kNoBaseline, kWithinTolerance };
// "match", "mismatch", "no baseline", "within tolerance" (an environment without a baseline
// whose image is within the case's tolerance of the nearest environment's golden image).
const char* ToString(CaseStatus status);

struct CaseOutcome {
  std::string name;
  std::string kind;
  CaseStatus status = CaseStatus::kMatch;
  std::string pixel_hash;                     // of the new render
  std::string perceptual_hash;                // luminance DCT hash of the new render
  std::vector<std::string> accepted;          // for this environment (empty: no baseline)
  std::optional<ImageComparison> comparison;  // with the golden image, when one is kept
  int stored_perceptual_distance = -1;        // to the stored perceptual hash; -1: none stored
  std::vector<std::string> notes;             // e.g. a golden image file that is missing
  bool updated = false;                       // update mode: the baseline changed
  // The rule the case passed by: "hash" (an accepted pixel hash), "tolerance" (manifest.h
  // Tolerance), "new environment" (--allow-new-env), or "" when it fails.
  std::string rule;
};

struct CheckResult {
  std::filesystem::path manifest;
  Environment environment;
  bool environment_recorded = false;               // some case has a baseline for it
  std::optional<std::string> nearest_environment;  // recorded key with fewest differences
  std::vector<std::string> differing_components;   // from the nearest one
  std::vector<CaseOutcome> cases;
  bool update = false;
  bool allow_new_environment = false;
  bool report_failures_only = false;  // the HTML report lists the failing cases only
  std::optional<std::filesystem::path> report_index;

  // A case fails on a mismatch, or without a baseline unless new environments are allowed;
  // nothing fails in update mode.
  bool Fails(const CaseOutcome& c) const;
  std::size_t Failures() const;
  bool Passed() const { return Failures() == 0; }
  int ExitStatus() const { return Passed() ? 0 : 1; }
};

}  // namespace gyrophase::regress
