#include "render/item_painter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <type_traits>
#include <utility>
#include <variant>

namespace gyrophase::render {
namespace {

using figure::Rgba;

constexpr float kAaFringePx = 1.0f;  // quads extend this far beyond a shape for edge coverage

// Which opaque surfaces a frame has: spheres are handled analytically on the CPU, meshes
// through the occluder depth texture.
struct Occlusion {
  bool any = false;
  bool meshes = false;  // look up the occluder depth texture
};

Occlusion OcclusionIn(const figure::Figure& figure, int view) {
  Occlusion occlusion;
  if (view == figure::kPageFrame) return occlusion;
  for (const figure::Item& item : figure.items) {
    if (const auto* s = std::get_if<figure::Sphere>(&item)) occlusion.any |= s->view == view;
    if (const auto* m = std::get_if<figure::Mesh>(&item); m != nullptr && m->view == view) {
      occlusion.any = true;
      occlusion.meshes = true;
    }
  }
  return occlusion;
}

}  // namespace

ItemPainter::ItemPainter(const GlApi& gl, const figure::FontSet& fonts)
    : gl_(gl),
      fonts_(fonts),
      line_(gl, "line_vertex.glsl", "line_geometry.glsl", "line_fragment.glsl"),
      marker_(gl, "marker_vertex.glsl", "marker_geometry.glsl", "marker_fragment.glsl"),
      mesh_(gl, "mesh_vertex.glsl", "", "mesh_fragment.glsl"),
      text_(gl, "text_vertex.glsl", "", "text_fragment.glsl"),
      vertex_array_(MakeVertexArray(gl)) {}

std::size_t ItemPainter::Upload(DrawList& list, GLenum target, const void* data,
                                std::size_t bytes) const {
  list.pool_ = &pool_;
  GlName buffer;
  if (pool_.empty()) {
    buffer = MakeBuffer(gl_);
  } else {
    buffer = std::move(pool_.back());
    pool_.pop_back();
  }
  // The element array binding is the vertex array's state.
  if (target == GL_ELEMENT_ARRAY_BUFFER) gl_.BindVertexArray(vertex_array_.get());
  gl_.BindBuffer(target, buffer.get());
  gl_.BufferData(target, static_cast<GLsizeiptr>(bytes), data, GL_STREAM_DRAW);
  list.buffers_.push_back(std::move(buffer));
  return list.buffers_.size() - 1;
}

std::size_t ItemPainter::Upload(DrawList& list, const std::vector<float>& vertices) const {
  return Upload(list, GL_ARRAY_BUFFER, vertices.data(), vertices.size() * sizeof(float));
}

DrawList::Command& ItemPainter::NewCommand(DrawList& list, const Program& program, GLenum mode,
                                           std::size_t buffer,
                                           std::initializer_list<int> attribute_sizes,
                                           GLsizei count) const {
  DrawList::Command& command = list.commands_.emplace_back();
  command.program = &program;
  command.mode = mode;
  command.buffer = buffer;
  command.attributes = attribute_sizes;
  command.count = count;
  return command;
}

void ItemPainter::SetColor(const Program& program, const char* name, const Rgba& c) const {
  gl_.Uniform4f(program.Uniform(name), static_cast<float>(c.r), static_cast<float>(c.g),
                static_cast<float>(c.b), static_cast<float>(c.a));
}

void ItemPainter::SetCommon(const Program& program, bool occluder_depth, Part part,
                            const Band& band) const {
  program.Use();
  gl_.Uniform2f(program.Uniform("u_target_px"), static_cast<float>(target_width_),
                static_cast<float>(target_height_));
  gl_.Uniform2f(program.Uniform("u_band_origin_px"), 0.0f, static_cast<float>(band.y0));
  gl_.Uniform2f(program.Uniform("u_band_px"), static_cast<float>(target_width_),
                static_cast<float>(band.rows));
  gl_.Uniform1i(program.Uniform("u_occluder_depth"), 0);
  gl_.Uniform1i(program.Uniform("u_occlusion"), occluder_depth ? 1 : 0);
  gl_.Uniform1i(program.Uniform("u_part"), static_cast<GLint>(part));
}

// The clip in target pixels, rounded to whole pixels, then moved into the band.
void ItemPainter::Scissor(const std::optional<figure::Rect>& clip, double px_per_pt,
                          const Band& band) const {
  if (!clip) {
    gl_.Disable(GL_SCISSOR_TEST);
    return;
  }
  const auto x0 = std::lround(clip->x * px_per_pt), y0 = std::lround(clip->y * px_per_pt);
  const auto x1 = std::lround((clip->x + clip->width) * px_per_pt);
  const auto y1 = std::lround((clip->y + clip->height) * px_per_pt);
  gl_.Enable(GL_SCISSOR_TEST);
  gl_.Scissor(static_cast<GLint>(x0), static_cast<GLint>(y0 - band.y0),
              static_cast<GLsizei>(std::max(0L, x1 - x0)),
              static_cast<GLsizei>(std::max(0L, y1 - y0)));
}

void ItemPainter::AddTriangles(DrawList& list, const TriangleMesh& triangles, const Rgba& fill,
                               const figure::Shading& shading) const {
  if (triangles.indices.empty()) return;
  const std::size_t index_buffer = Upload(list, GL_ELEMENT_ARRAY_BUFFER, triangles.indices.data(),
                                          triangles.indices.size() * sizeof(std::uint32_t));
  DrawList::Command& c = NewCommand(list, mesh_, GL_TRIANGLES, Upload(list, triangles.vertices),
                                    {3, 3}, static_cast<GLsizei>(triangles.indices.size()));
  c.indices = index_buffer;
  const Eigen::Vector3d light = shading.light_camera.normalized();
  c.state = [this, fill, light, shading] {
    SetColor(mesh_, "u_fill", fill);
    gl_.Uniform3f(mesh_.Uniform("u_light"), static_cast<float>(light.x()),
                  static_cast<float>(light.y()), static_cast<float>(light.z()));
    gl_.Uniform1f(mesh_.Uniform("u_ambient"), static_cast<float>(shading.ambient));
    gl_.Uniform1f(mesh_.Uniform("u_diffuse"), static_cast<float>(shading.diffuse));
    gl_.Enable(GL_DEPTH_TEST);
    gl_.DepthFunc(GL_LESS);
  };
  c.after = [this] { gl_.Disable(GL_DEPTH_TEST); };
}

DrawList ItemPainter::RecordOccluders(const figure::Figure& figure, const TargetFrame& frame) {
  DrawList list;
  list.px_per_pt_ = frame.px_per_pt();
  for (const figure::Item& item : figure.items) {
    if (const auto* m = std::get_if<figure::Mesh>(&item)) {
      AddTriangles(list, MeshTriangles(frame, *m), m->fill, m->shading);
    }
  }
  return list;
}

// A line strip or marker stream (`stride` floats a vertex, laid out as (4, 1)) of `view`,
// inside `clip`: in one pass where the view has no opaque surface, else the part in front in
// `style` and the part behind in `behind` (not drawn where empty); both passes draw the one
// uploaded stream.
template <class Style>
void ItemPainter::AddInParts(DrawList& list, const std::vector<float>& stream, int stride, int view,
                             const Style& style, const std::optional<Style>& behind,
                             const std::optional<figure::Rect>& clip, const figure::Figure& figure,
                             double px_per_pt) {
  if (stream.empty()) return;
  const std::size_t index = Upload(list, stream);
  const auto count = static_cast<GLsizei>(stream.size() / static_cast<std::size_t>(stride));
  const Occlusion occlusion = OcclusionIn(figure, view);
  if (!occlusion.any) {
    AddPass(list, style, index, count, false, Part::kAll, clip, px_per_pt);
  } else {
    AddPass(list, style, index, count, occlusion.meshes, Part::kInFront, clip, px_per_pt);
    if (behind)
      AddPass(list, *behind, index, count, occlusion.meshes, Part::kBehind, clip, px_per_pt);
  }
}

void ItemPainter::AddPass(DrawList& list, const figure::Stroke& stroke, std::size_t buffer,
                          GLsizei count, bool occluder_depth, Part part,
                          const std::optional<figure::Rect>& clip, double scale) {
  const double width_px = stroke.width_pt * scale;
  if (width_px <= 0.0 || stroke.color.a <= 0.0) return;
  DrawList::Command& c = NewCommand(list, line_, GL_LINE_STRIP_ADJACENCY, buffer, {4, 1}, count);
  c.occluder_depth = occluder_depth;
  c.part = part;
  c.clip = clip;
  // Lines thinner than a pixel are drawn one pixel wide with proportionally less alpha.
  const double half = std::max(0.5, 0.5 * width_px);
  std::array<float, figure::kMaxDashEntries> dash{};
  const std::size_t dashes = std::min(stroke.dash_pt.size(), figure::kMaxDashEntries);
  for (std::size_t i = 0; i < dashes; ++i) dash[i] = static_cast<float>(stroke.dash_pt[i] * scale);
  // A translucent stroke covers each sample at most once (no darker joins): the stencil
  // marks what this stroke has drawn, with the next reference (the whole stencil cleared,
  // outside any clip, when the references would pass 255).
  const bool translucent = stroke.color.a < 1.0;
  int reference = 0;
  if (translucent) {
    c.clear_stencil = stencil_ref_ == 255;
    if (c.clear_stencil) stencil_ref_ = 0;
    reference = ++stencil_ref_;
  }
  const Rgba color = stroke.color;
  const double dash_offset = stroke.dash_offset_pt * scale;
  c.state = [this, half, width_px, color, dash, dashes, dash_offset, translucent, reference] {
    gl_.Uniform1f(line_.Uniform("u_line_half_width_px"), static_cast<float>(half));
    gl_.Uniform1f(line_.Uniform("u_quad_half_width_px"), static_cast<float>(half) + kAaFringePx);
    gl_.Uniform1f(line_.Uniform("u_alpha_scale"), static_cast<float>(std::min(1.0, width_px)));
    SetColor(line_, "u_color", color);
    gl_.Uniform1i(line_.Uniform("u_dash_count"), static_cast<GLint>(dashes));
    gl_.Uniform1fv(line_.Uniform("u_dash"), static_cast<GLsizei>(figure::kMaxDashEntries),
                   dash.data());
    gl_.Uniform1f(line_.Uniform("u_dash_offset"), static_cast<float>(dash_offset));
    if (!translucent) return;
    gl_.Enable(GL_STENCIL_TEST);
    gl_.StencilFunc(GL_NOTEQUAL, reference, 0xFF);
    gl_.StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  };
  if (translucent) c.after = [this] { gl_.Disable(GL_STENCIL_TEST); };
}

void ItemPainter::AddPass(DrawList& list, const figure::MarkerStyle& style, std::size_t buffer,
                          GLsizei count, bool occluder_depth, Part part,
                          const std::optional<figure::Rect>& clip, double scale) const {
  const double radius = 0.5 * style.size_pt * scale;
  const double edge_half = 0.5 * style.edge_width_pt * scale;
  if (radius <= 0.0) return;
  DrawList::Command& c = NewCommand(list, marker_, GL_POINTS, buffer, {4, 1}, count);
  c.occluder_depth = occluder_depth;
  c.part = part;
  c.clip = clip;
  c.state = [this, style, radius, edge_half] {
    gl_.Uniform1i(marker_.Uniform("u_shape"), static_cast<GLint>(style.shape));
    gl_.Uniform1f(marker_.Uniform("u_radius_px"), static_cast<float>(radius));
    gl_.Uniform1f(marker_.Uniform("u_edge_half_px"), static_cast<float>(edge_half));
    gl_.Uniform1f(marker_.Uniform("u_quad_half_px"),
                  static_cast<float>(radius + edge_half) + kAaFringePx);
    SetColor(marker_, "u_fill", style.fill);
    SetColor(marker_, "u_edge", style.edge);
  };
}

void ItemPainter::Add(DrawList& list, const figure::Polyline& polyline,
                      const figure::Figure& figure, const TargetFrame& frame) {
  AddInParts(list, LineStrip(frame, polyline), kLineStride, polyline.view, polyline.stroke,
             polyline.behind, polyline.clip, figure, frame.px_per_pt());
}

void ItemPainter::Add(DrawList& list, const figure::MarkerSet& markers,
                      const figure::Figure& figure, const TargetFrame& frame) {
  AddInParts(list, MarkerPoints(frame, markers), kMarkerStride, markers.view, markers.style,
             markers.behind, markers.clip, figure, frame.px_per_pt());
}

GlyphAtlas ItemPainter::BuildAtlas(DrawList& list, const figure::Figure& figure, std::size_t first,
                                   std::size_t last, double scale) const {
  std::set<GlyphKey> keys;
  for (std::size_t i = first; i < last; ++i) {
    if (const auto* t = std::get_if<figure::Text>(&figure.items[i])) {
      const long size = std::lround(t->size_pt * scale * 64.0);
      for (const figure::PlacedGlyph& g : fonts_.Layout(t->font, t->utf8).glyphs) {
        keys.insert({t->font, g.glyph_index, size});
      }
    }
  }
  GlyphAtlas atlas(fonts_, keys);
  list.atlas_ = MakeTexture(gl_);
  gl_.ActiveTexture(GL_TEXTURE1);
  gl_.BindTexture(GL_TEXTURE_2D, list.atlas_.get());
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.width(), atlas.height(), 0, GL_RED,
                 GL_UNSIGNED_BYTE, atlas.coverage().data());
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_.ActiveTexture(GL_TEXTURE0);
  return atlas;
}

void ItemPainter::Add(DrawList& list, const figure::Text& label, const TargetFrame& frame,
                      const GlyphAtlas& atlas) const {
  const double scale = frame.px_per_pt();
  const double size_px = label.size_pt * scale;
  const long size_26_6 = std::lround(size_px * 64.0);
  const figure::GlyphRun run = fonts_.Layout(label.font, label.utf8);
  const Eigen::Vector3d anchor = frame.ToTarget(label.view, label.anchor);
  const Eigen::Vector2d origin(anchor.x() + label.offset_x_pt * scale,
                               anchor.y() + label.offset_y_pt * scale);
  const double angle = label.rotation_deg * 3.14159265358979323846 / 180.0;
  const Eigen::Vector2d along(std::cos(angle), std::sin(angle)), across(-along.y(), along.x());
  const double dx = figure::AlignmentOffsetX(label.halign, run) * size_px;
  const double dy = figure::AlignmentOffsetY(label.valign, run) * size_px;
  std::vector<float> quads;
  for (const figure::PlacedGlyph& placed : run.glyphs) {
    const AtlasGlyph& g = atlas.Find({label.font, placed.glyph_index, size_26_6});
    if (g.width == 0 || g.rows == 0) continue;
    // Glyph origins on whole pixels keep the atlas texels on pixel centres (exact copies).
    const Eigen::Vector2d pen = origin + (dx + placed.x_em * size_px) * along + dy * across;
    const Eigen::Vector2d o(std::round(pen.x()), std::round(pen.y()));
    auto corner = [&](int cx, int cy) {
      const Eigen::Vector2d p = o + static_cast<double>(g.left + cx * g.width) * along +
                                static_cast<double>(g.top - cy * g.rows) * across;
      quads.insert(quads.end(),
                   {static_cast<float>(p.x()), static_cast<float>(p.y()),
                    static_cast<float>(g.x + cx * g.width), static_cast<float>(g.y + cy * g.rows)});
    };
    for (auto [cx, cy] : {std::pair{0, 0}, {1, 0}, {0, 1}, {1, 0}, {1, 1}, {0, 1}}) corner(cx, cy);
  }
  if (quads.empty()) return;
  DrawList::Command& c = NewCommand(list, text_, GL_TRIANGLES, Upload(list, quads), {4},
                                    static_cast<GLsizei>(quads.size() / 4));
  const Rgba color = label.color;
  c.state = [this, color] {
    gl_.Uniform1i(text_.Uniform("u_atlas"), 1);
    SetColor(text_, "u_color", color);
  };
}

void ItemPainter::Add(DrawList& list, const figure::Sphere& sphere, const figure::Figure& figure,
                      const TargetFrame& frame, bool depth_read_later) {
  const SphereSurface surface = UniformShading(sphere.shading) && !depth_read_later
                                    ? SphereSurface::kSilhouette
                                    : SphereSurface::kHemisphere;
  AddTriangles(list, SphereTriangles(frame, sphere, surface), sphere.fill, sphere.shading);
  if (sphere.outline) Add(list, SphereOutline(figure, frame, sphere), figure, frame);
}

void ItemPainter::Add(DrawList& list, const figure::Mesh& m, const TargetFrame& frame) const {
  AddTriangles(list, MeshTriangles(frame, m), m.fill, m.shading);
}

DrawList ItemPainter::Record(const figure::Figure& figure, const TargetFrame& frame,
                             std::size_t first, std::size_t last) {
  DrawList list;
  list.px_per_pt_ = frame.px_per_pt();
  const GlyphAtlas atlas = BuildAtlas(list, figure, first, last, frame.px_per_pt());
  // One past the last item that tests depth (a mesh or a sphere), over the whole figure: the
  // items after `last` (a static layer's moving items) count too.
  std::size_t depth_tested_end = 0;
  for (std::size_t i = 0; i < figure.items.size(); ++i)
    if (std::holds_alternative<figure::Mesh>(figure.items[i]) ||
        std::holds_alternative<figure::Sphere>(figure.items[i]))
      depth_tested_end = i + 1;
  for (std::size_t i = first; i < last; ++i) {
    std::visit(
        [&](const auto& it) {
          using T = std::decay_t<decltype(it)>;
          if constexpr (std::is_same_v<T, figure::Text>) {
            Add(list, it, frame, atlas);
          } else if constexpr (std::is_same_v<T, figure::Sphere>) {
            Add(list, it, figure, frame, i + 1 < depth_tested_end);
          } else if constexpr (std::is_same_v<T, figure::Mesh>) {
            Add(list, it, frame);
          } else {
            Add(list, it, figure, frame);
          }
        },
        figure.items[i]);
  }
  return list;
}

void ItemPainter::Replay(const DrawList& list, const Band& band) const {
  if (list.atlas_.get() != 0) {
    gl_.ActiveTexture(GL_TEXTURE1);
    gl_.BindTexture(GL_TEXTURE_2D, list.atlas_.get());
    gl_.ActiveTexture(GL_TEXTURE0);
  }
  gl_.Enable(GL_BLEND);
  gl_.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied colour
  gl_.BindVertexArray(vertex_array_.get());
  for (const DrawList::Command& c : list.commands_) {
    gl_.BindBuffer(GL_ARRAY_BUFFER, list.buffers_[c.buffer].get());
    int stride = 0;
    for (int size : c.attributes) stride += size;
    int offset = 0;
    GLuint location = 0;
    for (int size : c.attributes) {
      gl_.EnableVertexAttribArray(location);
      gl_.VertexAttribPointer(location, size, GL_FLOAT, GL_FALSE,
                              static_cast<GLsizei>(stride * sizeof(float)),
                              reinterpret_cast<const void*>(offset * sizeof(float)));
      offset += size;
      ++location;
    }
    if (c.clear_stencil) {
      gl_.Disable(GL_SCISSOR_TEST);
      gl_.ClearStencil(0);
      gl_.Clear(GL_STENCIL_BUFFER_BIT);
    }
    Scissor(c.clip, list.px_per_pt_, band);
    SetCommon(*c.program, c.occluder_depth, c.part, band);
    if (c.state) c.state();
    if (c.indices) {
      gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, list.buffers_[*c.indices].get());
      gl_.DrawElements(c.mode, c.count, GL_UNSIGNED_INT, nullptr);
    } else {
      gl_.DrawArrays(c.mode, 0, c.count);
    }
    if (c.after) c.after();
  }
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Disable(GL_BLEND);
}

}  // namespace gyrophase::render
