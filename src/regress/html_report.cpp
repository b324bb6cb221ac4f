#include "regress/html_report.h"

#include <sstream>

#include "regress/base64.h"

namespace gyrophase::regress {
namespace {

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em; color: #222; }
h1 { font-size: 1.4em; } h2 { font-size: 1.15em; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.5em 0; }
td, th { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; vertical-align: top; }
.match { color: #176b2c; } .mismatch, .no-baseline { color: #b00020; font-weight: bold; }
.allowed { color: #8a5a00; font-weight: bold; }
pre { background: #f4f4f4; padding: 0.6em; overflow-x: auto; }
.images { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
figure { margin: 0; } figcaption { font-size: 0.9em; color: #555; margin-bottom: 0.3em; }
figure img { max-width: 45vw; border: 1px solid #999; display: block; }
.zoom img { image-rendering: pixelated; }
.flip { position: relative; display: inline-block; cursor: crosshair; }
.flip img.golden { position: absolute; left: 0; top: 0; opacity: 0; }
.flip:hover img.golden { opacity: 1; }
)";

// Marks the page once every image has loaded or failed, for readers and headless checks.
// (No '<' or '&' in it, so that the page stays well-formed XML as well as HTML.)
constexpr const char* kScript = R"(
window.addEventListener('load', function () {
  var decoded = 0, broken = 0;
  for (const image of document.images) {
    if (image.complete ? image.naturalWidth > 0 : false) ++decoded; else ++broken;
  }
  document.body.setAttribute('data-images-decoded', String(decoded));
  document.body.setAttribute('data-images-broken', String(broken));
});
)";

std::string DataUri(const std::vector<std::uint8_t>& png) {
  return "data:image/png;base64," + Base64(png);
}

std::string StatusClass(const CaseOutcome& c, bool allow_new) {
  switch (c.status) {
    case CaseStatus::kMatch:
      return "match";
    case CaseStatus::kMismatch:
      return "mismatch";
    case CaseStatus::kNoBaseline:
      return allow_new ? "allowed" : "no-baseline";
    case CaseStatus::kWithinTolerance:
      return "allowed";
  }
  return "";
}

void Figure(std::ostringstream& out, const std::string& caption, const std::string& css_class,
            const std::vector<std::uint8_t>& png) {
  if (png.empty()) return;
  out << "<figure class=\"" << css_class << "\"><figcaption>" << EscapeHtml(caption)
      << "</figcaption><img alt=\"" << EscapeHtml(caption) << "\" src=\"" << DataUri(png)
      << "\"/></figure>\n";
}

void FailingCase(std::ostringstream& out, const CheckResult& result, const ReportCase& rc) {
  const CaseOutcome& c = *rc.outcome;
  const ReportImages& im = rc.images;
  out << "<section class=\"case\" id=\"case-" << EscapeHtml(c.name) << "\" data-case=\""
      << EscapeHtml(c.name) << "\">\n<h2>" << EscapeHtml(c.name) << " <span class=\""
      << StatusClass(c, result.allow_new_environment) << "\">" << ToString(c.status)
      << "</span></h2>\n<pre class=\"metrics\">" << EscapeHtml(Details(c)) << "</pre>\n";
  out << "<div class=\"images\">\n";
  if (!im.golden.empty()) {
    out << "<figure class=\"new\"><figcaption>new (hover: golden)</figcaption>"
           "<div class=\"flip\"><img class=\"new\" alt=\"new\" src=\""
        << DataUri(im.fresh) << "\"/><img class=\"golden\" alt=\"golden\" src=\""
        << DataUri(im.golden) << "\"/></div></figure>\n";
  } else {
    Figure(out, "new", "new", im.fresh);
  }
  Figure(out, "golden", "golden", im.golden);
  Figure(out, "diff (magenta: over the threshold, light orange: within it, blue: changed box)",
         "diff", im.diff);
  out << "</div>\n";
  if (!im.zoom_fresh.empty()) {
    const PixelBox& b = im.zoom_box;
    const std::string where = "x " + std::to_string(b.x0) + ".." + std::to_string(b.x1 - 1) +
                              ", y " + std::to_string(b.y0) + ".." + std::to_string(b.y1 - 1) +
                              ", ×" + std::to_string(im.zoom_factor);
    out << "<div class=\"images zoom\">\n";
    Figure(out, "new, " + where, "zoom", im.zoom_fresh);
    Figure(out, "golden, " + where, "zoom", im.zoom_golden);
    Figure(out, "diff, " + where, "zoom", im.zoom_diff);
    out << "</div>\n";
  }
  out << "</section>\n";
}

}  // namespace

std::string EscapeHtml(std::string_view text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string FormatHtmlReport(const CheckResult& result, const std::vector<ReportCase>& failing) {
  const std::size_t failed = result.Failures();
  const std::string title = "gyrophase check: " + CountOfFailures(failed, result.cases.size());
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" "
         "lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<title>"
      << EscapeHtml(title) << "</title>\n<style>" << kStyle
      << "</style>\n</head>\n<body data-failing=\"" << failed << "\">\n<h1>" << EscapeHtml(title)
      << "</h1>\n";
  out << "<p>Manifest: <code>" << EscapeHtml(result.manifest.string()) << "</code></p>\n";
  out << "<h2>Environment</h2>\n<p>Key: <code>" << EscapeHtml(result.environment.key) << "</code> ";
  if (result.environment_recorded) {
    out << "(recorded in the manifest)";
  } else {
    out << "<span class=\"no-baseline\">no baseline in the manifest</span>";
    if (result.nearest_environment) {
      out << "; nearest recorded: <code>" << EscapeHtml(*result.nearest_environment)
          << "</code>, differing in:";
      for (const auto& name : result.differing_components)
        out << " <code>" << EscapeHtml(name) << "</code>";
    }
  }
  out << "</p>\n<table>\n";
  for (const auto& c : result.environment.components)
    out << "<tr><th>" << EscapeHtml(c.name) << "</th><td><code>" << EscapeHtml(c.value)
        << "</code></td></tr>\n";
  out << "</table>\n<h2>Cases</h2>\n<table>\n<tr><th>case</th><th>kind</th><th>status</th>"
         "<th>pixel hash</th></tr>\n";
  std::size_t hidden = 0;
  for (const CaseOutcome& c : result.cases) {
    if (result.report_failures_only && !result.Fails(c)) {
      ++hidden;
      continue;
    }
    const bool linked = c.status != CaseStatus::kMatch;
    out << "<tr><td>";
    if (linked) out << "<a href=\"#case-" << EscapeHtml(c.name) << "\">";
    out << EscapeHtml(c.name) << (linked ? "</a>" : "") << "</td><td>" << EscapeHtml(c.kind)
        << "</td><td class=\"" << StatusClass(c, result.allow_new_environment) << "\">"
        << ToString(c.status) << "</td><td><code>" << c.pixel_hash << "</code></td></tr>\n";
  }
  out << "</table>\n";
  if (hidden > 0)
    out << "<p>" << hidden << (hidden == 1 ? " passing case is" : " passing cases are")
        << " not listed (--failures-only).</p>\n";
  for (const ReportCase& rc : failing) FailingCase(out, result, rc);
  out << "<script>" << kScript << "</script>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace gyrophase::regress
