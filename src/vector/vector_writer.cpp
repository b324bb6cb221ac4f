#include "vector/vector_writer.h"

#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo-ps.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "figure/occlusion.h"
#include "figure/view.h"
#include "vector/hidden_lines.h"

namespace gyrophase::vector {
namespace {

constexpr double kMiterLimit = 2.0;  // = 1 / sin(30°): bevel where the turn passes 120°
constexpr const char* kFixedDate = "2000-01-01T00:00:00";

cairo_status_t Append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void Check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo: ") + what + ": " + cairo_status_to_string(status));
}

std::string XmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// PostScript DSC text: printable ASCII only (the provenance is ASCII; anything else becomes ?).
std::string DscText(const std::string& text) {
  std::string out;
  for (char c : text) out += (c >= 32 && c < 127) ? c : '?';
  return out;
}

enum class Pass { kHidden, kVisible };

class Painter {
 public:
  Painter(cairo_t* cr, const figure::Figure& figure, const figure::FontSet& fonts, bool with_text)
      : cr_(cr),
        figure_(figure),
        fonts_(fonts),
        height_(figure.page.HeightPt()),
        with_text_(with_text) {
    for (const figure::Item& item : figure.items)
      if (const auto* s = std::get_if<figure::Sphere>(&item)) occluded_.insert(s->view);
  }
  ~Painter() {
    for (auto& [font, face] : faces_) cairo_font_face_destroy(face);
  }
  Painter(const Painter&) = delete;
  Painter& operator=(const Painter&) = delete;

  void Paint() {
    Background();
    // In the items' order, as the GL renderer paints them: a sphere, then each item's hidden
    // parts (in its `behind` look, over the sphere) and its visible ones.
    for (const figure::Item& item : figure_.items) {
      if (const auto* sphere = std::get_if<figure::Sphere>(&item)) {
        DrawSphere(*sphere);
        continue;
      }
      DrawItem(item, Pass::kHidden);
      DrawItem(item, Pass::kVisible);
    }
  }

 private:
  Eigen::Vector2d Page(int frame, const figure::Point& p) const {
    const figure::PagePoint q = figure::ProjectInFrame(figure_, frame, p);
    return {q.x_pt, height_ - q.y_pt};
  }

  void Source(figure::Rgba c) const { cairo_set_source_rgba(cr_, c.r, c.g, c.b, c.a); }

  void Background() const {
    Source(figure_.page.background);
    cairo_paint(cr_);
  }

  void ClipTo(const std::optional<figure::Rect>& clip) const {
    if (!clip) return;
    cairo_rectangle(cr_, clip->x, height_ - clip->y - clip->height, clip->width, clip->height);
    cairo_clip(cr_);
  }

  // `arc_pt`: the page length of the curve before this path, which moves the dash pattern on.
  void SetStroke(const figure::Stroke& s, double arc_pt = 0.0) const {
    Source(s.color);
    cairo_set_line_width(cr_, s.width_pt);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_BUTT);
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_MITER);
    cairo_set_miter_limit(cr_, kMiterLimit);
    cairo_set_dash(cr_, s.dash_pt.data(), static_cast<int>(s.dash_pt.size()),
                   s.dash_offset_pt + (s.dash_pt.empty() ? 0.0 : arc_pt));
  }

  // Page length of `line` from its point 0 to the parameter `at` (hidden_lines.h's start).
  double ArcLengthTo(const figure::Polyline& line, double at) const {
    const std::size_t n = line.points.size();
    double arc = 0.0;
    for (std::size_t k = 0; k < n && static_cast<double>(k) < at; ++k) {
      const double segment =
          (Page(line.view, line.points[(k + 1) % n]) - Page(line.view, line.points[k])).norm();
      arc += segment * std::min(1.0, at - static_cast<double>(k));
    }
    return arc;
  }

  void StrokePath(const std::vector<figure::Point>& points, int frame, bool close,
                  const figure::Stroke& stroke, double arc_pt = 0.0) const {
    if (points.size() < 2 || stroke.width_pt <= 0.0 || stroke.color.a <= 0.0) return;
    cairo_new_path(cr_);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector2d p = Page(frame, points[k]);
      (k == 0 ? cairo_move_to : cairo_line_to)(cr_, p.x(), p.y());
    }
    if (close) cairo_close_path(cr_);
    SetStroke(stroke, arc_pt);
    cairo_stroke(cr_);
  }

  void DrawItem(const figure::Item& item, Pass pass) {
    std::visit(
        [&](const auto& it) {
          using T = std::decay_t<decltype(it)>;
          if constexpr (std::is_same_v<T, figure::Polyline>) {
            DrawLine(it, pass);
          } else if constexpr (std::is_same_v<T, figure::MarkerSet>) {
            DrawMarkers(it, pass);
          } else if constexpr (std::is_same_v<T, figure::Text>) {
            if (pass == Pass::kVisible && with_text_) DrawText(it);
          } else if constexpr (std::is_same_v<T, figure::Mesh>) {
            if (pass == Pass::kVisible) DrawMesh(it);
          }
        },
        item);
  }

  void DrawLine(const figure::Polyline& line, Pass pass) const {
    cairo_save(cr_);
    ClipTo(line.clip);
    if (!occluded_.count(line.view)) {
      if (pass == Pass::kVisible) StrokePath(line.points, line.view, line.closed, line.stroke);
    } else {
      const std::vector<VisibilityRun> runs = SplitByVisibility(figure_, line);
      for (const VisibilityRun& run : runs) {
        if (run.hidden != (pass == Pass::kHidden)) continue;
        const figure::Stroke* stroke =
            run.hidden ? (line.behind ? &*line.behind : nullptr) : &line.stroke;
        // A closed curve wholly on one side stays one closed path.
        const bool whole = line.closed && runs.size() == 1;
        if (stroke)
          StrokePath(run.points, line.view, whole, *stroke,
                     stroke->dash_pt.empty() ? 0.0 : ArcLengthTo(line, run.start));
      }
    }
    cairo_restore(cr_);
  }

  void DrawMarkers(const figure::MarkerSet& set, Pass pass) const {
    cairo_save(cr_);
    ClipTo(set.clip);
    const bool occluded = occluded_.count(set.view) > 0;
    for (std::size_t i = 0; i < set.positions.size(); ++i) {
      const bool hidden = occluded && figure::HiddenBySphere(figure_, set.view, set.positions[i]);
      if (!occluded && pass == Pass::kHidden) continue;
      if (hidden != (pass == Pass::kHidden)) continue;
      if (hidden && !set.behind) continue;
      const figure::MarkerStyle& style = hidden ? *set.behind : set.style;
      const Eigen::Vector2d at = Page(set.view, set.positions[i]);
      Eigen::Vector2d direction(1.0, 0.0);
      if (i < set.directions.size() && set.directions[i].norm() > 0.0) {
        const Eigen::Vector2d d = Page(set.view, set.positions[i] + set.directions[i]) - at;
        if (d.norm() > 0.0) direction = d.normalized();
      }
      Marker(at, direction, style);
    }
    cairo_restore(cr_);
  }

  // The shapes of shaders/marker_fragment.glsl, vertices on the circle of radius size/2.
  void Marker(const Eigen::Vector2d& at, const Eigen::Vector2d& direction,
              const figure::MarkerStyle& style) const {
    const double r = 0.5 * style.size_pt;
    cairo_new_path(cr_);
    const auto polygon = [&](std::vector<Eigen::Vector2d> v, bool flip_y) {
      for (std::size_t k = 0; k < v.size(); ++k) {
        const Eigen::Vector2d p = at + r * Eigen::Vector2d(v[k].x(), flip_y ? -v[k].y() : v[k].y());
        (k == 0 ? cairo_move_to : cairo_line_to)(cr_, p.x(), p.y());
      }
      cairo_close_path(cr_);
    };
    const double h = std::sqrt(0.5);
    switch (style.shape) {
      case figure::MarkerShape::kCircle:
        cairo_arc(cr_, at.x(), at.y(), r, 0.0, 2.0 * std::numbers::pi);
        cairo_close_path(cr_);
        break;
      case figure::MarkerShape::kSquare:
        polygon({{-h, -h}, {h, -h}, {h, h}, {-h, h}}, false);
        break;
      case figure::MarkerShape::kDiamond:
        polygon({{1, 0}, {0, 1}, {-1, 0}, {0, -1}}, false);
        break;
      case figure::MarkerShape::kTriangleUp:  // page up is cairo −y
        polygon({{0, 1}, {-0.8660254, -0.5}, {0.8660254, -0.5}}, true);
        break;
      case figure::MarkerShape::kTriangleDown:
        polygon({{0, -1}, {-0.8660254, 0.5}, {0.8660254, 0.5}}, true);
        break;
      case figure::MarkerShape::kArrowHead: {
        // Along `direction` (cairo coordinates): tip, back corners, notch.
        const Eigen::Vector2d a = direction, b(-direction.y(), direction.x());
        const std::array<Eigen::Vector2d, 4> v = {
            Eigen::Vector2d(1.0, 0.0), {-0.8, 0.6}, {-0.45, 0.0}, {-0.8, -0.6}};
        for (std::size_t k = 0; k < v.size(); ++k) {
          const Eigen::Vector2d p = at + r * (v[k].x() * a + v[k].y() * b);
          (k == 0 ? cairo_move_to : cairo_line_to)(cr_, p.x(), p.y());
        }
        cairo_close_path(cr_);
        break;
      }
    }
    if (style.fill.a > 0.0) {
      Source(style.fill);
      cairo_fill_preserve(cr_);
    }
    if (style.edge_width_pt > 0.0 && style.edge.a > 0.0) {
      Source(style.edge);
      cairo_set_line_width(cr_, style.edge_width_pt);
      cairo_set_line_join(cr_, CAIRO_LINE_JOIN_MITER);
      cairo_set_miter_limit(cr_, 10.0);
      cairo_set_dash(cr_, nullptr, 0, 0.0);
      cairo_stroke_preserve(cr_);
    }
    cairo_new_path(cr_);
  }

  cairo_font_face_t* Face(figure::Font font) {
    auto it = faces_.find(font);
    if (it != faces_.end()) return it->second;
    cairo_font_face_t* face = cairo_ft_font_face_create_for_ft_face(fonts_.Face(font), 0);
    Check(cairo_font_face_status(face), "font face");
    return faces_.emplace(font, face).first->second;
  }

  void DrawText(const figure::Text& text) {
    if (text.utf8.empty()) return;
    const figure::GlyphRun run = fonts_.Layout(text.font, text.utf8);
    const Eigen::Vector2d anchor = Page(text.view, text.anchor);
    const double size = text.size_pt;
    const double dx = figure::AlignmentOffsetX(text.halign, run) * size;
    const double dy = figure::AlignmentOffsetY(text.valign, run) * size;
    cairo_save(cr_);
    cairo_translate(cr_, anchor.x() + text.offset_x_pt, anchor.y() - text.offset_y_pt);
    cairo_rotate(cr_, -text.rotation_deg * std::numbers::pi / 180.0);
    cairo_set_font_face(cr_, Face(text.font));
    cairo_set_font_size(cr_, size);
    cairo_font_options_t* options = cairo_font_options_create();
    cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
    cairo_set_font_options(cr_, options);
    cairo_font_options_destroy(options);
    std::vector<cairo_glyph_t> glyphs;
    for (const figure::PlacedGlyph& g : run.glyphs)
      glyphs.push_back({g.glyph_index, dx + g.x_em * size, -dy});
    Source(text.color);
    cairo_show_glyphs(cr_, glyphs.data(), static_cast<int>(glyphs.size()));
    cairo_restore(cr_);
  }

  // The disc with its Lambert shading (the mesh shader's: fill · min(ambient + diffuse ·
  // max(0, n·l), 1)) as a radial gradient. Lambert's level sets are not circles, so no radial
  // gradient is exact; this one is centred on the highlight h (where n = l) and reaches the
  // farthest rim point, R(1 + |h|), and the colour at distance ρ from h is the mean of the exact
  // shading over the part of the circle of radius ρ about h that lies on the disc: the best
  // function of ρ alone in the mean-square sense. For the default light its RMS error over the
  // disc is 1 % of the fill (tests/vector/sphere_shading_test.cpp), where a gradient from the
  // highlight to the rim with the stops of one diameter is off by 6 %.
  void DrawSphere(const figure::Sphere& sphere) const {
    const figure::View& view = figure_.views[static_cast<std::size_t>(sphere.view)];
    const Eigen::Vector2d c = Page(sphere.view, sphere.center);
    const double R = sphere.radius * figure::PointsPerWorldUnit(view);
    const figure::Shading& s = sphere.shading;
    const Eigen::Vector3d l = s.light_camera.normalized();
    const auto lambert = [&](double x, double y) {  // x, y in units of R, page orientation
      const double z = std::sqrt(std::max(0.0, 1.0 - x * x - y * y));
      return std::min(1.0,
                      s.ambient + s.diffuse * std::max(0.0, x * l.x() + y * l.y() + z * l.z()));
    };
    cairo_new_path(cr_);
    cairo_arc(cr_, c.x(), c.y(), R, 0.0, 2.0 * std::numbers::pi);
    const Eigen::Vector2d h(l.x(), l.y());  // the highlight, page orientation, units of R
    const double reach = 1.0 + h.norm();
    cairo_pattern_t* pattern = cairo_pattern_create_radial(
        c.x() + R * h.x(), c.y() - R * h.y(), 0.0, c.x() + R * h.x(), c.y() - R * h.y(), R * reach);
    constexpr int kStops = 32;         // the shading's curvature is largest at the rim
    constexpr int kRingSamples = 256;  // per circle about h
    double previous = lambert(h.x(), h.y());
    for (int k = 0; k <= kStops; ++k) {
      const double rho = reach * k / kStops;
      double sum = 0.0;
      int inside = 0;
      for (int j = 0; j < kRingSamples; ++j) {
        const double a = 2.0 * std::numbers::pi * j / kRingSamples;
        const double x = h.x() + rho * std::cos(a), y = h.y() + rho * std::sin(a);
        if (x * x + y * y > 1.0) continue;
        sum += lambert(x, y);
        ++inside;
      }
      const double shade = inside > 0 ? sum / inside : previous;  // the last circle grazes the rim
      previous = shade;
      cairo_pattern_add_color_stop_rgba(pattern, static_cast<double>(k) / kStops,
                                        sphere.fill.r * shade, sphere.fill.g * shade,
                                        sphere.fill.b * shade, sphere.fill.a);
    }
    cairo_set_source(cr_, pattern);
    cairo_pattern_destroy(pattern);
    cairo_fill(cr_);
    if (sphere.outline) {
      cairo_new_path(cr_);
      cairo_arc(cr_, c.x(), c.y(), R, 0.0, 2.0 * std::numbers::pi);
      cairo_close_path(cr_);
      SetStroke(*sphere.outline);
      cairo_stroke(cr_);
    }
  }

  // Flat-shaded triangles, back to front.
  void DrawMesh(const figure::Mesh& mesh) const {
    const figure::View& view = figure_.views[static_cast<std::size_t>(mesh.view)];
    const figure::ViewBasis basis = figure::BasisOf(view.camera);
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      double depth = 0.0;
      for (std::uint32_t v : mesh.triangles[t]) depth += mesh.positions[v].dot(basis.toward_viewer);
      order.push_back({depth, t});
    }
    std::sort(order.begin(), order.end());
    const Eigen::Vector3d l = mesh.shading.light_camera.normalized();
    for (const auto& [depth, t] : order) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      cairo_new_path(cr_);
      for (std::size_t k = 0; k < 3; ++k) {
        const std::uint32_t v = mesh.triangles[t][k];
        n += mesh.normals[v].normalized();
        const Eigen::Vector2d p = Page(mesh.view, mesh.positions[v]);
        (k == 0 ? cairo_move_to : cairo_line_to)(cr_, p.x(), p.y());
      }
      cairo_close_path(cr_);
      const Eigen::Vector3d nc(n.dot(basis.right), n.dot(basis.up), n.dot(basis.toward_viewer));
      const double k =
          mesh.shading.ambient + mesh.shading.diffuse * std::max(0.0, nc.normalized().dot(l));
      Source({std::min(1.0, mesh.fill.r * k), std::min(1.0, mesh.fill.g * k),
              std::min(1.0, mesh.fill.b * k), mesh.fill.a});
      cairo_fill_preserve(cr_);
      cairo_set_line_width(cr_, 0.05);  // seals the seams between neighbouring triangles
      cairo_stroke(cr_);
    }
  }

  cairo_t* cr_;
  const figure::Figure& figure_;
  const figure::FontSet& fonts_;
  double height_;
  bool with_text_;
  std::set<int> occluded_;  // views with spheres
  std::map<figure::Font, cairo_font_face_t*> faces_;
};

// The PostScript %%CreationDate comment, the one timestamp Cairo writes there, made constant.
void FixCreationDate(std::string& ps) {
  const std::string key = "%%CreationDate:";
  const std::size_t at = ps.find(key);
  if (at == std::string::npos) return;
  const std::size_t end = ps.find('\n', at);
  ps.replace(at, end - at, key + " (" + kFixedDate + ")");
}

// The SVG <metadata>, after the root element's opening tag.
void AddSvgMetadata(std::string& svg, const VectorMetadata& m) {
  const std::size_t root = svg.find("<svg");
  if (root == std::string::npos) return;
  const std::size_t end = svg.find('>', root);
  if (end == std::string::npos) return;
  const std::string block = "\n<title>" + XmlEscaped(m.title) + "</title>\n<metadata>" +
                            "<creator>" + XmlEscaped(m.creator) + "</creator><subject>" +
                            XmlEscaped(m.subject) + "</subject></metadata>";
  svg.insert(end + 1, block);
}

}  // namespace

std::optional<VectorFormat> VectorFormatOfFile(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  if (dot == std::string_view::npos) return std::nullopt;
  std::string ext(path.substr(dot + 1));
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == "pdf") return VectorFormat::kPdf;
  if (ext == "svg") return VectorFormat::kSvg;
  if (ext == "eps") return VectorFormat::kEps;
  if (ext == "ps") return VectorFormat::kPs;
  return std::nullopt;
}

std::string WriteVector(const figure::Figure& figure, VectorFormat format,
                        const VectorMetadata& metadata, const figure::FontSet& fonts,
                        bool with_text) {
  std::string out;
  const double W = figure.page.WidthPt(), H = figure.page.HeightPt();
  cairo_surface_t* surface = nullptr;
  switch (format) {
    case VectorFormat::kPdf:
      surface = cairo_pdf_surface_create_for_stream(Append, &out, W, H);
      cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, metadata.title.c_str());
      cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, metadata.creator.c_str());
      cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_SUBJECT, metadata.subject.c_str());
      cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, kFixedDate);
      break;
    case VectorFormat::kSvg:
      surface = cairo_svg_surface_create_for_stream(Append, &out, W, H);
      cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_PT);
      break;
    case VectorFormat::kEps:
    case VectorFormat::kPs:
      surface = cairo_ps_surface_create_for_stream(Append, &out, W, H);
      cairo_ps_surface_set_eps(surface, format == VectorFormat::kEps);
      cairo_ps_surface_dsc_comment(surface, ("%%Title: " + DscText(metadata.title)).c_str());
      cairo_ps_surface_dsc_comment(surface, ("%%Creator: " + DscText(metadata.creator)).c_str());
      break;
  }
  Check(cairo_surface_status(surface), "surface");
  cairo_t* cr = cairo_create(surface);
  {
    Painter painter(cr, figure, fonts, with_text);
    painter.Paint();
  }
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t finished = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  // Cairo's font caches hold the FontSet's FreeType faces beyond this call; with every Cairo
  // object destroyed, this drops them, so a face is never used after its FontSet is gone.
  cairo_debug_reset_static_data();
  Check(status, "drawing");
  Check(finished, "writing");
  if (format == VectorFormat::kSvg) AddSvgMetadata(out, metadata);
  if (format == VectorFormat::kEps || format == VectorFormat::kPs) FixCreationDate(out);
  return out;
}

std::string CairoVersion() { return cairo_version_string(); }

}  // namespace gyrophase::vector
