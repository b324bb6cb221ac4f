#pragma once
// Evaluating the cases of a check (check.h), before anything is written: which cases a run
// selects, whether the current rendering environment is recorded (and if not, the nearest
// recorded one), and per case the new render, its hashes and its status against the hashes
// accepted for the environment. A case that does not match is compared with its reference
// baseline (this environment's, else the nearest environment's, else the case's first): the
// perceptual distance to its stored hash and, when the golden image exists, the full metrics;
// notes say what could not be compared and why.
//
// Failure: InputError for an unknown case name (the message lists the cases), a bad golden
// image file, a bad stored perceptual hash or bad case options; std::runtime_error from the
// renderer.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "figure/image.h"
#include "io/png.h"
#include "regress/case_renderer.h"
#include "regress/check_result.h"
#include "regress/manifest.h"

namespace gyrophase::regress {

// One evaluated case: what the report and the update need besides the outcome.
struct EvaluatedCase {
  const Case* c = nullptr;              // in the manifest it was evaluated from
  std::size_t index = 0;                // of the case in the manifest
  figure::Image image;                  // the new render
  std::optional<figure::Image> golden;  // the reference golden image, when it was compared
  CaseOutcome outcome;
};

// The cases named in `names`, in manifest order; every case when `names` is empty.
std::vector<const Case*> SelectCases(const Manifest& manifest,
                                     const std::vector<std::string>& names);

// Sets result.environment_recorded (some case has a baseline for result.environment) and, when
// it is not, the recorded environment with the fewest differing components (the first of
// equals) and those components.
void FindNearestEnvironment(const Manifest& manifest, CheckResult& result);

// Renders `c` (a case of `manifest`) and evaluates it against the environment of `result`
// (after FindNearestEnvironment). A golden image declaring more than max_png_pixels pixels is
// refused (InputError) before it is decoded.
EvaluatedCase EvaluateCase(const Manifest& manifest, const Case& c, CaseRenderer& renderer,
                           const CheckResult& result,
                           std::uint64_t max_png_pixels = io::kDefaultMaxPngPixels);

}  // namespace gyrophase::regress
