// The HTML report's case table with and without --failures-only (regress/html_report.h).

#include "regress/html_report.h"

#include <gtest/gtest.h>

namespace gyrophase::regress {
namespace {

CheckResult TwoCases(bool failures_only) {
  CheckResult r;
  r.manifest = "set.toml";
  r.environment.key = "env";
  CaseOutcome pass, fail;
  pass.name = "passing-case";
  pass.kind = "demo";
  pass.status = CaseStatus::kMatch;
  fail.name = "failing-case";
  fail.kind = "demo";
  fail.status = CaseStatus::kMismatch;
  r.cases = {pass, fail};
  r.report_failures_only = failures_only;
  return r;
}

TEST(HtmlReport, FailuresOnlyListsTheFailingCasesAndCountsTheOthers) {
  const std::string all = FormatHtmlReport(TwoCases(false), {});
  EXPECT_NE(all.find(">passing-case<"), std::string::npos);
  EXPECT_NE(all.find("failing-case"), std::string::npos);
  EXPECT_EQ(all.find("not listed"), std::string::npos);
  const std::string failing = FormatHtmlReport(TwoCases(true), {});
  EXPECT_EQ(failing.find("passing-case"), std::string::npos);
  EXPECT_NE(failing.find("failing-case"), std::string::npos);
  EXPECT_NE(failing.find("1 passing case is not listed (--failures-only)."), std::string::npos);
}

}  // namespace
}  // namespace gyrophase::regress
