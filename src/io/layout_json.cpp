#include "io/layout_json.h"

namespace gyrophase {

nlohmann::json ToJson(const figure::LayoutAudit& audit, const figure::Page& page) {
  using nlohmann::json;
  const auto box = [](const figure::Rect& r) { return json::array({r.x, r.y, r.width, r.height}); };
  json entries = json::array();
  for (const figure::AuditEntry& e : audit.entries)
    entries.push_back({{"kind", figure::ToString(e.kind)},
                       {"label", e.label},
                       {"names", e.names},
                       {"box", box(e.box)},
                       {"outside_page", e.outside_page},
                       {"overlaps", e.overlaps}});
  return {{"page", {{"width_pt", page.WidthPt()}, {"height_pt", page.HeightPt()}}},
          {"totals",
           {{"entries", audit.entries.size()},
            {"outside_page", audit.outside_page},
            {"text_overlaps", audit.text_overlaps},
            {"label_curve_overlaps", audit.label_curve_overlaps}}},
          {"content", box(audit.content)},
          {"entries", entries}};
}

}  // namespace gyrophase
