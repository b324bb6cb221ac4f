#pragma once
// The layout audit of a figure description (figure.h): the page box of every text, marker,
// arrow head and curve it draws, and what overlaps what, so that tests and users
// (`--layout-report FILE.json`) can check a figure without looking at it.
//
// Boxes are in page points (origin bottom left), computed as the renderer places things:
// - text: the glyph run's advance by the font's ascender and descender at its size, aligned
//   and rotated about its offset anchor (text_layout.h);
// - markers and arrow heads: the square of the marker's size (plus its edge) about its
//   projected position; markers hidden behind a sphere (occlusion.h) without a `behind` style are not drawn;
// - curves: the box of their stroked segments (butt caps; for the page check) and their
//   segments (for the overlaps); parts behind a sphere count only with a `behind` style;
// - an item's clip rectangle (Polyline::clip, MarkerSet::clip) cuts its segments and boxes, and
//   markers outside it are not drawn;
// - spheres: the box of the silhouette (unit sphere about the view's target).
// Overlaps counted:
// - text over text: two text boxes that intersect (other than a legend's own rows touching);
// - a label over a curve it does not name: a text box that a curve segment crosses, unless the
//   text `names` that curve (Text::names = Polyline::id), or the curve is a legend's sample
//   (id "legend") or a filled box drawn as a wide line (id "background");
// A legend's texts, samples and markers carry "legend" (AuditEntry::names), so that a check
// can tell the key from the drawing.
// - outside the page: any box not inside the page.

#include <string>
#include <vector>

#include "figure/figure.h"
#include "figure/text_layout.h"

namespace gyrophase::figure {

enum class AuditKind { kText, kMarker, kArrowHead, kCurve, kSphere };
const char* ToString(AuditKind kind);  // "text", "marker", "arrow", "curve", "sphere"

struct AuditEntry {
  AuditKind kind = AuditKind::kText;
  int item = -1;      // index into Figure::items
  std::string label;  // the text of a text entry, the id of a curve
  std::string names;  // Text::names, Polyline::id or MarkerSet::id: what it belongs to
  Rect box;           // page points
  bool outside_page = false;
  std::vector<int> overlaps;  // indices of entries it overlaps (text: texts and curves)
};

struct LayoutAudit {
  std::vector<AuditEntry> entries;
  int outside_page = 0;          // entries not inside the page
  int text_overlaps = 0;         // pairs of texts that intersect
  int label_curve_overlaps = 0;  // (text, curve) pairs where the text does not name the curve
  Rect content;                  // the union of every entry's box
};

LayoutAudit AuditLayout(const Figure& figure, const FontSet& fonts);

// Whether two rectangles share interior points (touching edges do not count).
bool RectsOverlap(const Rect& a, const Rect& b);

// Whether the segment from (x0, y0) to (x1, y1) meets the rectangle (Liang–Barsky clipping).
bool SegmentCrossesRect(double x0, double y0, double x1, double y1, const Rect& r);

}  // namespace gyrophase::figure
