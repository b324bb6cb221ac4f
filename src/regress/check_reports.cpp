#include "regress/check_reports.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "regress/check_summary.h"
#include "regress/html_report.h"

namespace gyrophase::regress {
namespace {

// Text for XML attributes and content: the HTML report's escaping (its page is well-formed XML
// too), control characters other than tab and line breaks dropped first (XML 1.0 has none).
std::string Xml(const std::string& text) {
  std::string kept;
  for (char c : text)
    if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n' || c == '\r') kept += c;
  return EscapeHtml(kept);
}

}  // namespace

nlohmann::ordered_json ComparisonJson(const ImageComparison& m) {
  return {{"pixels_equal", m.pixels_equal},
          {"same_size", m.same_size},
          {"luma_distance", m.luma_distance},
          {"colour_distance", m.colour_distance},
          {"changed_pixels", m.changed_pixels},
          {"pixels_over_threshold", m.pixels_over_threshold},
          {"fraction_over_threshold", m.fraction_over_threshold},
          {"threshold", m.threshold},
          {"max_difference", m.max_difference}};
}

std::string JUnitXml(const CheckResult& result) {
  const std::string suite = result.manifest.stem().string();
  const std::size_t failures = result.Failures();
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites name=\"gyrophase check\" tests=\"" << result.cases.size() << "\" failures=\""
    << failures << "\" errors=\"0\">\n"
    << "  <testsuite name=\"" << Xml(suite) << "\" tests=\"" << result.cases.size()
    << "\" failures=\"" << failures << "\" errors=\"0\" skipped=\"0\">\n"
    << "    <properties>\n"
    << "      <property name=\"manifest\" value=\"" << Xml(result.manifest.string()) << "\"/>\n"
    << "      <property name=\"environment\" value=\"" << Xml(result.environment.key) << "\"/>\n";
  for (const EnvironmentComponent& c : result.environment.components)
    x << "      <property name=\"environment." << Xml(c.name) << "\" value=\"" << Xml(c.value)
      << "\"/>\n";
  x << "    </properties>\n";
  for (const CaseOutcome& c : result.cases) {
    x << "    <testcase classname=\"gyrophase.check." << Xml(suite) << "\" name=\"" << Xml(c.name)
      << "\"";
    if (!result.Fails(c)) {
      if (c.rule.empty() || c.rule == "hash") {
        x << "/>\n";
        continue;
      }
      x << ">\n      <system-out>" << Xml("passed by the " + c.rule + " rule\n" + Details(c))
        << "</system-out>\n    </testcase>\n";
      continue;
    }
    std::string details = Details(c);
    if (result.report_index) details += "report: " + result.report_index->string() + "\n";
    x << ">\n      <failure type=\"" << Xml(ToString(c.status)) << "\" message=\""
      << Xml(c.name + ": " + ToString(c.status)) << "\">" << Xml(details) << "</failure>\n"
      << "    </testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

std::string SummaryJson(const CheckResult& result) {
  nlohmann::ordered_json j;
  j["manifest"] = result.manifest.string();
  nlohmann::ordered_json components = nlohmann::ordered_json::object();
  for (const EnvironmentComponent& c : result.environment.components) components[c.name] = c.value;
  j["environment"] = {{"key", result.environment.key}, {"components", components}};
  j["environment_recorded"] = result.environment_recorded;
  j["nearest_environment"] =
      result.nearest_environment ? nlohmann::ordered_json(*result.nearest_environment) : nullptr;
  j["passed"] = result.Passed();
  j["failures"] = result.Failures();
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (const CaseOutcome& c : result.cases) {
    nlohmann::ordered_json e;
    e["name"] = c.name;
    e["kind"] = c.kind;
    e["status"] = ToString(c.status);
    e["fails"] = result.Fails(c);
    e["rule"] = c.rule.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(c.rule);
    e["pixel_hash"] = c.pixel_hash;
    e["perceptual_hash"] = c.perceptual_hash;
    e["accepted"] = c.accepted;
    e["comparison"] = c.comparison ? ComparisonJson(*c.comparison) : nlohmann::ordered_json();
    e["notes"] = c.notes;
    cases.push_back(std::move(e));
  }
  j["cases"] = cases;
  j["report"] = result.report_index ? nlohmann::ordered_json(result.report_index->string())
                                    : nlohmann::ordered_json(nullptr);
  return j.dump(2) + "\n";
}

}  // namespace gyrophase::regress
