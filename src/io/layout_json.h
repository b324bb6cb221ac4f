#pragma once
// The layout audit of a figure (figure/layout_audit.h) as JSON, for `--layout-report FILE.json`:
//   {"page": {"width_pt", "height_pt"},
//    "totals": {"entries", "outside_page", "text_overlaps", "label_curve_overlaps"},
//    "content": [x, y, width, height],
//    "entries": [{"kind", "label", "names", "box": [x, y, width, height], "outside_page",
//                 "overlaps": [entry indices]}]}
// in page points, origin at the bottom left.

#include <nlohmann/json.hpp>

#include "figure/figure.h"
#include "figure/layout_audit.h"

namespace gyrophase {

nlohmann::json ToJson(const figure::LayoutAudit& audit, const figure::Page& page);

}  // namespace gyrophase
