#pragma once
// The check driver behind `gyrophase check MANIFEST`: renders the cases of a golden set,
// compares their pixel hashes with the ones accepted for the current rendering environment,
// writes a report of what differs, and (with `update`) records the current results.
//
// Per case, in check mode:
//   match        the pixel hash is one of the accepted ones;
//   mismatch     a baseline for this environment exists and does not accept the hash;
//                with a golden image the report has the full metrics (image_comparison.h),
//                without one the perceptual-hash distance to the stored perceptual hash;
//   no baseline  the manifest has no baseline for this environment: fails unless
//                allow_new_environment.
// The check passes when every selected case matches (or has no baseline, when allowed).
//
// Report directory (when given; written even when everything passes):
//   index.html              one self-contained page (images embedded as data: URIs)
//   <case>/new.png, golden.png (when the manifest keeps one), diff.png, zoom-*.png,
//   <case>/metrics.txt      for every case that does not match
// Existing files of other names in the directory are left alone; index.html lists only this
// run's cases.
//
// Update mode (`update`): renders and compares as above, then, for the current environment
// only, sets each selected case's accepted hashes to the new one (or adds it, with
// `keep_accepted`), its perceptual hash, and its golden image when the manifest has a
// golden_dir (<golden_dir>/<environment key>/<case>.png), records the environment's
// components, and rewrites the manifest. Every render happens before anything is written;
// images are written before the manifest, each file atomically. Update mode passes.
//
// Failure: InputError for an unknown case name (the message lists the cases), a bad golden
// image file or bad case options; std::runtime_error from the renderer.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "regress/case_renderer.h"
#include "regress/environment_key.h"
#include "regress/image_comparison.h"
#include "regress/manifest.h"

namespace gyrophase::regress {

struct CheckOptions {
  std::optional<std::filesystem::path> report_dir = {};
  bool update = false;
  bool keep_accepted = false;  // with update: add the new hash to the accepted ones
  bool allow_new_environment = false;
  std::vector<std::string> case_names = {};  // empty: every case
};

enum class CaseStatus { kMatch, kMismatch, kNoBaseline };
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
  std::optional<std::filesystem::path> report_index;

  // A case fails on a mismatch, or without a baseline unless new environments are allowed;
  // nothing fails in update mode.
  bool Fails(const CaseOutcome& c) const;
  std::size_t Failures() const;
  bool Passed() const { return Failures() == 0; }
  int ExitStatus() const { return Passed() ? 0 : 1; }
};

CheckResult RunCheck(const std::filesystem::path& manifest_path, CaseRenderer& renderer,
                     const CheckOptions& options);

// "all 4 cases pass", "the case passes", "1 of 4 cases fails", "2 of 4 cases fail", "the case
// fails": for summaries and report titles.
std::string CountOfFailures(std::size_t failed, std::size_t total);

// Several lines on one case: its status, hashes, metrics and notes (for reports).
std::string Details(const CaseOutcome& outcome);

// The terminal summary: one line per case, the environment, what to do next.
std::string Summary(const CheckResult& result);

}  // namespace gyrophase::regress
