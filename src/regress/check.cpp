#include "regress/check.h"

#include "regress/baseline_update.h"
#include "regress/case_evaluation.h"
#include "regress/report_files.h"

namespace gyrophase::regress {

// The order is the contract of check.h: every case is rendered and evaluated before anything
// is written; the report comes before the update, which writes images before the manifest.
CheckResult RunCheck(const std::filesystem::path& manifest_path, CaseRenderer& renderer,
                     const CheckOptions& options) {
  Manifest m = ReadManifest(manifest_path);
  const std::vector<const Case*> selected = SelectCases(m, options.case_names);
  CheckResult r;
  r.manifest = manifest_path;
  r.update = options.update;
  r.allow_new_environment = options.allow_new_environment;
  r.report_failures_only = options.report_failures_only;
  r.environment = DeriveEnvironment(renderer.Environment(m.HasVectorCases()));
  FindNearestEnvironment(m, r);
  std::vector<EvaluatedCase> evaluated;
  for (const Case* c : selected)
    evaluated.push_back(EvaluateCase(m, *c, renderer, r, options.max_png_pixels));
  for (const EvaluatedCase& ec : evaluated) {
    r.cases.push_back(ec.outcome);
    CaseOutcome& o = r.cases.back();
    if (o.status == CaseStatus::kWithinTolerance) o.rule = "tolerance";
    if (o.status == CaseStatus::kNoBaseline && r.allow_new_environment) o.rule = "new environment";
  }
  if (options.report_dir) WriteReport(*options.report_dir, evaluated, r);
  if (options.update) UpdateBaselines(m, evaluated, options.keep_accepted, r);
  return r;
}

}  // namespace gyrophase::regress
