#pragma once
// What a physics command does with the validity of its scene (model/validity.h,
// docs/model.md §6): the options --strict (every physics command) and --allow-invalid (the
// commands that integrate the averaged equations: simulate, animate), the warnings and the
// report section.
//
//   guard.Check(validity)   before the work: every warning on stderr ("gyrophase: warning:
//                           ..."); a refusing command throws InputError (exit 2, naming
//                           --allow-invalid) when an axis is unstable and --allow-invalid is
//                           not given
//   ... the command writes all its outputs, its report starting with ValidityHeader ...
//   guard.Finish(validity)  after them: with --strict and any warning, ExitStatus(3)

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "model/validity.h"

namespace gyrophase::cli {

class ValidityGuard {
 public:
  enum class Policy { kWarn, kRefuseInvalid };
  ValidityGuard(CLI::App& command, Policy policy);

  void Check(const Validity& validity) const;
  void Finish(const Validity& validity) const;

 private:
  Policy policy_;
  bool strict_ = false;
  bool allow_invalid_ = false;
};

// One sentence per problem: an unstable or marginal axis, an averaging check past its bound.
std::vector<std::string> ValidityWarnings(const Validity& validity);

// The start of a text report: "WARNING: ..." per warning and an empty line (nothing if none).
std::string ValidityHeader(const Validity& validity);

// The report section: the suspension's verdict and every averaging check with its bound.
std::string ValidityReport(const Validity& validity);

}  // namespace gyrophase::cli
