#pragma once
// The HTML report of a check: one self-contained page (no external file, script or style is
// loaded; every image is embedded as a data: URI), viewable straight from a CI artifact.
//
// It shows the environment (key, components, and how it differs from the nearest recorded
// one when it has no baseline), a table of every selected case with its status, and for every
// case that does not match: its metrics, the new image (hovering it shows the golden image in
// its place), the golden image, the diff image, and zoomed crops of the changed region. With
// CheckResult::report_failures_only the table lists only the failing cases, and says how many
// passing ones it leaves out.
// A script marks the page once the images are decoded (body attributes
// data-images-decoded / data-images-broken), so a headless browser can check that it renders.
// The page is also well-formed XML (polyglot markup), so XML tools can validate it.

#include <cstdint>
#include <string>
#include <vector>

#include "regress/check.h"

namespace gyrophase::regress {

// Encoded PNGs of one failing case; empty vectors are left out of the page.
struct ReportImages {
  std::vector<std::uint8_t> fresh, golden, diff;
  std::vector<std::uint8_t> zoom_fresh, zoom_golden, zoom_diff;
  int zoom_factor = 1;
  PixelBox zoom_box;
};

struct ReportCase {
  const CaseOutcome* outcome = nullptr;
  ReportImages images;
};

std::string FormatHtmlReport(const CheckResult& result, const std::vector<ReportCase>& failing);

// HTML text escaping of &, <, >, " and '.
std::string EscapeHtml(std::string_view text);

}  // namespace gyrophase::regress
