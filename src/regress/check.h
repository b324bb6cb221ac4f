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
// image file (or one declaring more than max_png_pixels pixels) or bad case options;
// std::runtime_error from the renderer.

// The pieces, one file each: evaluating the cases (case_evaluation.h), the report files
// (report_files.h), the update (baseline_update.h), the result (check_result.h) and its text
// (check_summary.h, included here for the callers of RunCheck).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/png.h"
#include "regress/case_renderer.h"
#include "regress/check_result.h"
#include "regress/check_summary.h"

namespace gyrophase::regress {

struct CheckOptions {
  std::optional<std::filesystem::path> report_dir = {};
  bool update = false;
  bool keep_accepted = false;  // with update: add the new hash to the accepted ones
  bool allow_new_environment = false;
  // The HTML report lists only the cases that fail (the summary and --junit still list all).
  bool report_failures_only = false;
  std::vector<std::string> case_names = {};  // empty: every case
  // Golden PNGs declaring more pixels are refused (InputError) before decoding (io/png.h).
  std::uint64_t max_png_pixels = io::kDefaultMaxPngPixels;
};

CheckResult RunCheck(const std::filesystem::path& manifest_path, CaseRenderer& renderer,
                     const CheckOptions& options);

}  // namespace gyrophase::regress
