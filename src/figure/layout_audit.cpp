#include "figure/layout_audit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <variant>

#include "figure/occlusion.h"
#include "figure/view.h"

namespace gyrophase::figure {
namespace {

struct Segment {
  double x0, y0, x1, y1;
};

bool Inside(const Rect& box, const Rect& page) {
  constexpr double kSlackPt = 1e-6;
  return box.x >= page.x - kSlackPt && box.y >= page.y - kSlackPt &&
         box.x + box.width <= page.x + page.width + kSlackPt &&
         box.y + box.height <= page.y + page.height + kSlackPt;
}

bool Crosses(const Segment& s, const Rect& r) {
  return SegmentCrossesRect(s.x0, s.y0, s.x1, s.y1, r);
}

// The part of a segment inside a clip rectangle (Liang–Barsky), if any.
std::optional<Segment> Clipped(const Segment& s, const Rect& r) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {s.x0 - r.x, r.x + r.width - s.x0, s.y0 - r.y, r.y + r.height - s.y0};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return std::nullopt;
      continue;
    }
    const double t = q[i] / p[i];
    (p[i] < 0.0 ? t0 : t1) = p[i] < 0.0 ? std::max(t0, t) : std::min(t1, t);
    if (t0 > t1) return std::nullopt;
  }
  return Segment{s.x0 + t0 * dx, s.y0 + t0 * dy, s.x0 + t1 * dx, s.y0 + t1 * dy};
}

bool InsideClip(const std::optional<Rect>& clip, const PagePoint& p) {
  return !clip || (p.x_pt >= clip->x && p.x_pt <= clip->x + clip->width && p.y_pt >= clip->y &&
                   p.y_pt <= clip->y + clip->height);
}

// A box cut to a clip rectangle.
Rect Within(const Rect& box, const std::optional<Rect>& clip) {
  if (!clip) return box;
  const double x0 = std::max(box.x, clip->x), y0 = std::max(box.y, clip->y);
  const double x1 = std::min(box.x + box.width, clip->x + clip->width);
  const double y1 = std::min(box.y + box.height, clip->y + clip->height);
  return {x0, y0, std::max(0.0, x1 - x0), std::max(0.0, y1 - y0)};
}

Rect BoxOf(const std::vector<Eigen::Vector2d>& corners) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Eigen::Vector2d& c : corners) {
    x0 = std::min(x0, c.x());
    x1 = std::max(x1, c.x());
    y0 = std::min(y0, c.y());
    y1 = std::max(y1, c.y());
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

Rect TextBox(const Figure& figure, const Text& text, const FontSet& fonts) {
  const GlyphRun run = fonts.Layout(text.font, text.utf8);
  const PagePoint anchor = ProjectInFrame(figure, text.view, text.anchor);
  const Eigen::Vector2d origin(anchor.x_pt + text.offset_x_pt, anchor.y_pt + text.offset_y_pt);
  const double size = text.size_pt;
  const double x0 = AlignmentOffsetX(text.halign, run) * size, x1 = x0 + run.advance_em * size;
  const double base = AlignmentOffsetY(text.valign, run) * size;
  const double y0 = base + run.metrics.descender * size, y1 = base + run.metrics.ascender * size;
  const double angle = text.rotation_deg * M_PI / 180.0;
  const Eigen::Vector2d along(std::cos(angle), std::sin(angle)), across(-along.y(), along.x());
  std::vector<Eigen::Vector2d> corners;
  for (double x : {x0, x1})
    for (double y : {y0, y1}) corners.push_back(origin + x * along + y * across);
  return BoxOf(corners);
}

}  // namespace

bool RectsOverlap(const Rect& a, const Rect& b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

bool SegmentCrossesRect(double x0, double y0, double x1, double y1, const Rect& r) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = x1 - x0, dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - r.x, r.x + r.width - x0, y0 - r.y, r.y + r.height - y0};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

const char* ToString(AuditKind kind) {
  switch (kind) {
    case AuditKind::kText:
      return "text";
    case AuditKind::kMarker:
      return "marker";
    case AuditKind::kArrowHead:
      return "arrow";
    case AuditKind::kCurve:
      return "curve";
    case AuditKind::kSphere:
      return "sphere";
  }
  return "?";
}

LayoutAudit AuditLayout(const Figure& figure, const FontSet& fonts) {
  LayoutAudit audit;
  const Rect page{0.0, 0.0, figure.page.WidthPt(), figure.page.HeightPt()};
  std::vector<std::vector<Segment>> segments;  // per entry (curves only)
  std::vector<std::string> names;              // per entry (texts only)
  const auto add = [&](AuditKind kind, int item, std::string label, const Rect& box,
                       std::vector<Segment> s = {}, std::string n = {}) {
    AuditEntry entry;
    entry.kind = kind;
    entry.item = item;
    entry.label = std::move(label);
    entry.box = box;
    entry.names = n;
    entry.outside_page = !Inside(entry.box, page);
    audit.entries.push_back(std::move(entry));
    segments.push_back(std::move(s));
    names.push_back(std::move(n));
  };
  for (std::size_t i = 0; i < figure.items.size(); ++i) {
    const int index = static_cast<int>(i);
    const Item& item = figure.items[i];
    if (const Text* text = std::get_if<Text>(&item)) {
      if (text->utf8.empty()) continue;
      add(AuditKind::kText, index, text->utf8, TextBox(figure, *text, fonts), {}, text->names);
    } else if (const MarkerSet* set = std::get_if<MarkerSet>(&item)) {
      const bool arrow = set->style.shape == MarkerShape::kArrowHead;
      for (const Point& p : set->positions) {
        const bool hidden = HiddenBySphere(figure, set->view, p);
        if (hidden && !set->behind) continue;
        const MarkerStyle& style = hidden ? *set->behind : set->style;
        if (style.fill.a == 0.0 && (style.edge.a == 0.0 || style.edge_width_pt == 0.0)) continue;
        const PagePoint at = ProjectInFrame(figure, set->view, p);
        if (!InsideClip(set->clip, at)) continue;
        const double half = 0.5 * style.size_pt + 0.5 * style.edge_width_pt;
        add(arrow ? AuditKind::kArrowHead : AuditKind::kMarker, index, "",
            Within({at.x_pt - half, at.y_pt - half, 2 * half, 2 * half}, set->clip), {}, set->id);
      }
    } else if (const Polyline* line = std::get_if<Polyline>(&item)) {
      std::vector<Eigen::Vector2d> drawn;
      std::vector<Segment> s;
      const std::size_t n = line->points.size();
      const std::size_t count = line->closed ? n : (n == 0 ? 0 : n - 1);
      for (std::size_t k = 0; k < count; ++k) {
        const Point& a = line->points[k];
        const Point& b = line->points[(k + 1) % n];
        const bool hidden = HiddenBySphere(figure, line->view, 0.5 * (a + b));
        if (hidden && !line->behind) continue;
        PagePoint pa = ProjectInFrame(figure, line->view, a);
        PagePoint pb = ProjectInFrame(figure, line->view, b);
        if (line->clip) {
          const std::optional<Segment> in =
              Clipped({pa.x_pt, pa.y_pt, pb.x_pt, pb.y_pt}, *line->clip);
          if (!in) continue;
          pa = {in->x0, in->y0, pa.depth};
          pb = {in->x1, in->y1, pb.depth};
        }
        s.push_back({pa.x_pt, pa.y_pt, pb.x_pt, pb.y_pt});
        // The segment's stroke: butt caps, so its corners are the ends moved across it.
        Eigen::Vector2d across(pa.y_pt - pb.y_pt, pb.x_pt - pa.x_pt);
        const double length = across.norm();
        if (length > 0.0)
          across *= 0.5 * line->stroke.width_pt / length;
        else
          across = Eigen::Vector2d::Constant(0.5 * line->stroke.width_pt);
        for (const PagePoint& end : {pa, pb}) {
          drawn.emplace_back(Eigen::Vector2d(end.x_pt, end.y_pt) + across);
          drawn.emplace_back(Eigen::Vector2d(end.x_pt, end.y_pt) - across);
        }
      }
      if (drawn.empty()) continue;
      add(AuditKind::kCurve, index, line->id, Within(BoxOf(drawn), line->clip), std::move(s),
          line->id);
    } else if (const Sphere* sphere = std::get_if<Sphere>(&item)) {
      const View& v = figure.views[static_cast<std::size_t>(sphere->view)];
      const PagePoint c = ProjectInFrame(figure, sphere->view, sphere->center);
      const double r = sphere->radius * PointsPerWorldUnit(v);
      add(AuditKind::kSphere, index, "", {c.x_pt - r, c.y_pt - r, 2 * r, 2 * r});
    }
  }
  const std::size_t n = audit.entries.size();
  for (std::size_t a = 0; a < n; ++a) {
    AuditEntry& e = audit.entries[a];
    audit.outside_page += e.outside_page;
    if (e.kind != AuditKind::kText) continue;
    for (std::size_t b = 0; b < n; ++b) {
      if (a == b) continue;
      const AuditEntry& o = audit.entries[b];
      if (o.kind == AuditKind::kText && RectsOverlap(e.box, o.box)) {
        e.overlaps.push_back(static_cast<int>(b));
        audit.text_overlaps += a < b;
      } else if (o.kind == AuditKind::kCurve && o.label != "legend" && o.label != "background" &&
                 (names[a].empty() || names[a] != o.label)) {
        const bool crossed = std::any_of(segments[b].begin(), segments[b].end(),
                                         [&](const Segment& s) { return Crosses(s, e.box); });
        if (crossed) {
          e.overlaps.push_back(static_cast<int>(b));
          ++audit.label_curve_overlaps;
        }
      }
    }
  }
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const AuditEntry& e : audit.entries) {
    x0 = std::min(x0, e.box.x);
    y0 = std::min(y0, e.box.y);
    x1 = std::max(x1, e.box.x + e.box.width);
    y1 = std::max(y1, e.box.y + e.box.height);
  }
  if (n > 0) audit.content = {x0, y0, x1 - x0, y1 - y0};
  return audit;
}

}  // namespace gyrophase::figure
