#pragma once
// Update mode of a check (check.h), after every case is evaluated: for the current environment
// only, sets each evaluated case's accepted pixel hashes to the new one (or adds it, with
// `keep_accepted`) and its perceptual hash; when the manifest has a golden_dir, writes the new
// render as <golden_dir>/<environment key>/<case>.png (when its hash was not accepted, the file
// is missing or the baseline named another) and records that path. Marks each outcome whose
// baseline changed as updated, records the environment's components, and rewrites the
// manifest when anything changed. Images are written before the manifest, each file
// atomically; other environments' baselines are left as they are.
//
// Failure: InputError when a directory or file cannot be written.

#include <vector>

#include "regress/case_evaluation.h"
#include "regress/check_result.h"
#include "regress/manifest.h"

namespace gyrophase::regress {

// `cases` were evaluated from `manifest`; `cases[i]` is the evaluation of `result.cases[i]`.
void UpdateBaselines(Manifest& manifest, const std::vector<EvaluatedCase>& cases,
                     bool keep_accepted, CheckResult& result);

}  // namespace gyrophase::regress
