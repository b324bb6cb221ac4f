#include "regress/check_summary.h"

#include <sstream>

#include "regress/pixel_hash.h"

namespace gyrophase::regress {

std::string CountOfFailures(std::size_t failed, std::size_t total) {
  if (total == 1) return failed == 0 ? "the case passes" : "the case fails";
  if (failed == 0) return "all " + std::to_string(total) + " cases pass";
  return std::to_string(failed) + " of " + std::to_string(total) + " cases " +
         (failed == 1 ? "fails" : "fail");
}

std::string Details(const CaseOutcome& o) {
  std::ostringstream out;
  out << "case: " << o.name << " (" << o.kind << ")\nstatus: " << ToString(o.status) << "\n";
  out << "pixel hash: " << o.pixel_hash << "\n";
  if (o.accepted.empty()) out << "accepted for this environment: none (no baseline)\n";
  for (const auto& a : o.accepted) out << "accepted for this environment: " << a << "\n";
  out << "perceptual hash: " << o.perceptual_hash << "\n";
  if (o.stored_perceptual_distance >= 0)
    out << "perceptual distance to the stored hash: " << o.stored_perceptual_distance
        << " of 256\n";
  if (o.comparison) out << "comparison with the golden image:\n" << Describe(*o.comparison);
  for (const auto& note : o.notes) out << "note: " << note << "\n";
  return out.str();
}

std::string Summary(const CheckResult& r) {
  std::ostringstream out;
  out << "gyrophase check " << r.manifest.string() << "\nenvironment: " << r.environment.key;
  if (!r.environment_recorded) {
    out << " (NO BASELINE in the manifest";
    if (r.nearest_environment) {
      out << "; nearest recorded: " << *r.nearest_environment << ", differing in:";
      for (const auto& name : r.differing_components) out << " " << name;
    }
    out << ")";
  }
  out << "\n";
  const std::size_t failed = r.Failures();
  for (const CaseOutcome& c : r.cases) {
    const char* tag = c.status == CaseStatus::kMatch             ? "PASS"
                      : c.status == CaseStatus::kWithinTolerance ? "TOL "
                      : c.status == CaseStatus::kNoBaseline      ? "NEW "
                                                                 : "FAIL";
    out << "  " << tag << "  " << c.name;
    if (c.status == CaseStatus::kWithinTolerance)
      out << ": no baseline for this environment; passes by the tolerance rule";
    if (c.status == CaseStatus::kMismatch)
      out << ": pixel hash " << ShortHash(c.pixel_hash) << " is not accepted";
    if (c.status == CaseStatus::kNoBaseline)
      out << ": no baseline for this environment" << (r.allow_new_environment ? " (allowed)" : "");
    if (c.comparison && c.comparison->pixels_equal) {
      out << "; the same pixels as the golden image";
    } else if (c.comparison && !c.comparison->pixels_compared) {
      out << "; different sizes (new " << c.comparison->new_width << " x "
          << c.comparison->new_height << ", golden " << c.comparison->golden_width << " x "
          << c.comparison->golden_height << ")";
    } else if (c.comparison) {
      const ImageComparison& cmp = *c.comparison;
      out << "; " << cmp.changed_pixels << " pixels changed (" << cmp.pixels_over_threshold
          << " by more than " << cmp.threshold << "/255, at most " << cmp.max_difference << ")";
      if (!cmp.changed_box.Empty())
        out << " in x " << cmp.changed_box.x0 << ".." << cmp.changed_box.x1 - 1 << ", y "
            << cmp.changed_box.y0 << ".." << cmp.changed_box.y1 - 1;
    } else if (c.stored_perceptual_distance >= 0 && c.status != CaseStatus::kMatch) {
      out << "; perceptual distance " << c.stored_perceptual_distance << " of 256";
    }
    if (r.update && c.updated) out << " [updated]";
    out << "\n";
  }
  if (r.update) {
    out << "updated the baselines of environment " << r.environment.key << " in "
        << r.manifest.string() << "\n";
  } else if (failed == 0) {
    out << CountOfFailures(0, r.cases.size()) << "\n";
  } else {
    out << CountOfFailures(failed, r.cases.size());
    if (!r.environment_recorded)
      out << " (this environment has no baseline; --allow-new-env accepts that)";
    out << "\nto accept the new images: gyrophase check " << r.manifest.string() << " --update\n";
  }
  if (r.report_index) out << "report: " << r.report_index->string() << "\n";
  return out.str();
}

}  // namespace gyrophase::regress
