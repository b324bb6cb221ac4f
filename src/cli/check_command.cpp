// gyrophase check MANIFEST [--report DIR] [--update [--keep-accepted]] [--case NAME]...
// [--allow-new-env] [--max-pixels N] [--junit FILE.xml] [--summary FILE.json]: renders a golden set and compares it with the pixel hashes accepted for
// the current rendering environment (src/regress/check.h). Exit status 0 when every case
// matches, 1 when one does not (or the environment has no baseline), 2 for bad input.

#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.h"
#include "io/atomic_output.h"
#include "io/png.h"
#include "regress/case_renderer.h"
#include "regress/check.h"
#include "regress/check_reports.h"

namespace gyrophase::cli {
namespace {

struct CheckArguments {
  std::string manifest;
  std::optional<std::string> report;
  bool update = false;
  bool keep_accepted = false;
  bool allow_new_environment = false;
  bool failures_only = false;
  std::vector<std::string> cases;
  std::uint64_t max_pixels = io::kDefaultMaxPngPixels;
  std::optional<std::string> junit;
  std::optional<std::string> summary;
};

void Run(const CheckArguments& args) {
  regress::CheckOptions options;
  if (args.report) options.report_dir = *args.report;
  options.update = args.update;
  options.keep_accepted = args.keep_accepted;
  options.allow_new_environment = args.allow_new_environment;
  options.report_failures_only = args.failures_only;
  options.case_names = args.cases;
  options.max_png_pixels = args.max_pixels;
  RequireDistinctOutputs({{"--junit", args.junit}, {"--summary", args.summary}});
  // Bad targets fail before the rendering.
  std::optional<AtomicFile> junit, summary;
  if (args.junit) junit.emplace(*args.junit);
  if (args.summary) summary.emplace(*args.summary);
  const std::unique_ptr<regress::CaseRenderer> renderer = regress::MakeFigureCaseRenderer();
  const regress::CheckResult result = regress::RunCheck(args.manifest, *renderer, options);
  if (junit) {
    junit->Write(regress::JUnitXml(result));
    junit->Commit();
  }
  if (summary) {
    summary->Write(regress::SummaryJson(result));
    summary->Commit();
  }
  std::cout << regress::Summary(result);
  // A failed check: exit status 1. The report and the summary are complete.
  if (!result.Passed()) throw ExitStatus(result.ExitStatus());
}

}  // namespace

void RegisterCheckCommand(CLI::App& app) {
  auto args = std::make_shared<CheckArguments>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Render every case of a golden-set manifest and compare its pixel hash with the ones "
      "accepted for this rendering environment. Exit status 0: all match; 1: a mismatch or an "
      "environment without a baseline (see --report DIR for images, diffs and metrics).");
  cmd->add_option("manifest", args->manifest, "Golden-set manifest (TOML)")->required();
  cmd->add_option("--report", args->report,
                  "Write DIR/index.html (self-contained) and, per failing case, DIR/CASE/ with "
                  "the new, golden and diff images and metrics.txt");
  auto* update = cmd->add_flag(
      "--update", args->update,
      "Record the current images as accepted for this environment (hashes, golden images), "
      "rewriting the manifest; other environments are left alone");
  cmd->add_flag("--keep-accepted", args->keep_accepted,
                "With --update: add the new hashes to the accepted ones instead of replacing them")
      ->needs(update);
  cmd->add_flag("--failures-only", args->failures_only,
                "With --report: list only the failing cases in index.html");
  cmd->add_option("--case", args->cases, "Only this case (repeatable)");
  cmd->add_flag("--allow-new-env", args->allow_new_environment,
                "Pass cases that have no baseline for this environment (they are still listed)");
  cmd->add_option("--max-pixels", args->max_pixels,
                  "Refuse (exit 2) a golden PNG whose declared width x height exceeds N pixels, "
                  "before decoding it")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--junit", args->junit,
                  "Also write the result as JUnit XML to FILE.xml (a testcase per case; failures "
                  "with their metrics and the report's link), for CI systems");
  cmd->add_option("--summary", args->summary,
                  "Also write the result as JSON to FILE.json (status, hashes and metrics per "
                  "case, the environment)");
  cmd->callback([args] { Run(*args); });
}

}  // namespace gyrophase::cli
