#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>

#include "model/error.h"
#include "render/framebuffers.h"
#include "render/gl_resources.h"
#include "render/glyph_atlas.h"
#include "render/readback.h"
#include "render/static_layer_cache.h"
#include "render/target_geometry.h"

namespace gyrophase::render {
namespace {

using figure::Rgba;
using Clock = std::chrono::steady_clock;

constexpr float kAaFringePx = 1.0f;  // quads extend this far beyond a shape for edge coverage

double Seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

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

// Which part of a line or marker set a pass draws: the shaders' u_part (common.glsl).
enum class Part : GLint {
  kAll = 0,      // the whole item (its view has no opaque surface)
  kInFront = 1,  // what no opaque surface hides
  kBehind = 2,   // what an opaque surface hides
};

}  // namespace

struct Renderer::Impl {
  Impl(RenderContext& ctx, const std::filesystem::path& font_directory)
      : context(ctx),
        gl(ctx),
        fonts(font_directory),
        line(gl, "line_vertex.glsl", "line_geometry.glsl", "line_fragment.glsl"),
        marker(gl, "marker_vertex.glsl", "marker_geometry.glsl", "marker_fragment.glsl"),
        mesh(gl, "mesh_vertex.glsl", "", "mesh_fragment.glsl"),
        text(gl, "text_vertex.glsl", "", "text_fragment.glsl"),
        vertex_array(MakeVertexArray(gl)),
        vertex_buffer(MakeBuffer(gl)),
        index_buffer(MakeBuffer(gl)),
        resolver(gl) {
    gl.Check("compiling the shader programs");
  }

  void EnsureFramebuffers(PixelSize page, int samples, int factor);
  void Upload(const std::vector<float>& vertices, std::initializer_list<int> attribute_sizes);
  void SetColor(const Program& program, const char* name, const Rgba& color) const;
  void SetCommon(const Program& program, bool occluder_depth, Part part) const;
  void Scissor(const std::optional<figure::Rect>& clip) const;

  void DrawOccluders(const figure::Figure& figure, const TargetFrame& frame);
  void DrawTriangles(const TriangleMesh& triangles, const figure::Rgba& fill,
                     const figure::Shading& shading);
  void Draw(const figure::Polyline& line, const figure::Figure& figure, const TargetFrame& frame);
  template <class Style>
  void DrawInParts(const std::vector<float>& stream, int stride, int view, const Style& style,
                   const std::optional<Style>& behind, const std::optional<figure::Rect>& clip,
                   const figure::Figure& figure, double px_per_pt);
  void DrawPass(const figure::Stroke& stroke, GLsizei count, bool occluder_depth, Part part,
                double px_per_pt);
  void Draw(const figure::MarkerSet& markers, const figure::Figure& figure,
            const TargetFrame& frame);
  void DrawPass(const figure::MarkerStyle& style, GLsizei count, bool occluder_depth, Part part,
                double px_per_pt);
  void Draw(const figure::Text& text, const TargetFrame& frame, const GlyphAtlas& atlas);
  void Draw(const figure::Sphere& sphere, const figure::Figure& figure, const TargetFrame& frame);
  void Draw(const figure::Mesh& mesh, const TargetFrame& frame);
  GlyphAtlas BuildAtlas(const figure::Figure& figure, std::size_t first, std::size_t last,
                        double px_per_pt);
  void DrawItems(const figure::Figure& figure, const TargetFrame& frame, std::size_t first,
                 std::size_t last);

  RenderContext& context;
  GlApi gl;
  figure::FontSet fonts;
  Program line, marker, mesh, text;
  GlName vertex_array, vertex_buffer, index_buffer;
  SampleResolver resolver;
  GlName atlas_texture;
  Framebuffers buffers;
  StaticLayerCache layer_cache;
  double px_per_pt = 1.0;
  int stencil_ref = 0;
};

void Renderer::Impl::EnsureFramebuffers(PixelSize page, int samples, int factor) {
  if (buffers.Fit(page, samples, factor)) return;
  buffers = {};  // before the new set: both would be in memory
  layer_cache.Release();
  buffers = MakeFramebuffers(gl, page, samples, factor);
}

void Renderer::Impl::Upload(const std::vector<float>& vertices,
                            std::initializer_list<int> attribute_sizes) {
  gl.BindVertexArray(vertex_array.get());
  gl.BindBuffer(GL_ARRAY_BUFFER, vertex_buffer.get());
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                vertices.data(), GL_STREAM_DRAW);
  int stride = 0;
  for (int size : attribute_sizes) stride += size;
  int offset = 0;
  GLuint location = 0;
  for (int size : attribute_sizes) {
    gl.EnableVertexAttribArray(location);
    gl.VertexAttribPointer(location, size, GL_FLOAT, GL_FALSE,
                           static_cast<GLsizei>(stride * sizeof(float)),
                           reinterpret_cast<const void*>(offset * sizeof(float)));
    offset += size;
    ++location;
  }
}

void Renderer::Impl::SetColor(const Program& program, const char* name, const Rgba& c) const {
  gl.Uniform4f(program.Uniform(name), static_cast<float>(c.r), static_cast<float>(c.g),
               static_cast<float>(c.b), static_cast<float>(c.a));
}

void Renderer::Impl::SetCommon(const Program& program, bool occluder_depth, Part part) const {
  program.Use();
  gl.Uniform2f(program.Uniform("u_target_px"), static_cast<float>(buffers.target_width()),
               static_cast<float>(buffers.target_height()));
  gl.Uniform1i(program.Uniform("u_occluder_depth"), 0);
  gl.Uniform1i(program.Uniform("u_occlusion"), occluder_depth ? 1 : 0);
  gl.Uniform1i(program.Uniform("u_part"), static_cast<GLint>(part));
}

void Renderer::Impl::Scissor(const std::optional<figure::Rect>& clip) const {
  if (!clip) {
    gl.Disable(GL_SCISSOR_TEST);
    return;
  }
  const auto x0 = std::lround(clip->x * px_per_pt), y0 = std::lround(clip->y * px_per_pt);
  const auto x1 = std::lround((clip->x + clip->width) * px_per_pt);
  const auto y1 = std::lround((clip->y + clip->height) * px_per_pt);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(static_cast<GLint>(x0), static_cast<GLint>(y0),
             static_cast<GLsizei>(std::max(0L, x1 - x0)),
             static_cast<GLsizei>(std::max(0L, y1 - y0)));
}

void Renderer::Impl::DrawTriangles(const TriangleMesh& triangles, const Rgba& fill,
                                   const figure::Shading& shading) {
  if (triangles.indices.empty()) return;
  SetCommon(mesh, false, Part::kAll);
  SetColor(mesh, "u_fill", fill);
  const Eigen::Vector3d light = shading.light_camera.normalized();
  gl.Uniform3f(mesh.Uniform("u_light"), static_cast<float>(light.x()),
               static_cast<float>(light.y()), static_cast<float>(light.z()));
  gl.Uniform1f(mesh.Uniform("u_ambient"), static_cast<float>(shading.ambient));
  gl.Uniform1f(mesh.Uniform("u_diffuse"), static_cast<float>(shading.diffuse));
  Upload(triangles.vertices, {3, 3});
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer.get());
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                static_cast<GLsizeiptr>(triangles.indices.size() * sizeof(std::uint32_t)),
                triangles.indices.data(), GL_STREAM_DRAW);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(triangles.indices.size()), GL_UNSIGNED_INT,
                  nullptr);
  gl.Disable(GL_DEPTH_TEST);
}

void Renderer::Impl::DrawOccluders(const figure::Figure& figure, const TargetFrame& frame) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, buffers.occluder.get());
  gl.ClearDepth(1.0);
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  for (const figure::Item& item : figure.items) {
    if (const auto* m = std::get_if<figure::Mesh>(&item)) {
      DrawTriangles(MeshTriangles(frame, *m), m->fill, m->shading);
    }
  }
}

// A line strip or marker stream (`stride` floats a vertex, laid out as (4, 1)) of `view`,
// inside `clip`: in one pass where the view has no opaque surface, else the part in front in
// `style` and the part behind in `behind` (not drawn where empty).
template <class Style>
void Renderer::Impl::DrawInParts(const std::vector<float>& stream, int stride, int view,
                                 const Style& style, const std::optional<Style>& behind,
                                 const std::optional<figure::Rect>& clip,
                                 const figure::Figure& figure, double scale) {
  if (stream.empty()) return;
  Upload(stream, {4, 1});
  Scissor(clip);
  const auto count = static_cast<GLsizei>(stream.size() / static_cast<std::size_t>(stride));
  const Occlusion occlusion = OcclusionIn(figure, view);
  if (!occlusion.any) {
    DrawPass(style, count, false, Part::kAll, scale);
  } else {
    DrawPass(style, count, occlusion.meshes, Part::kInFront, scale);
    if (behind) DrawPass(*behind, count, occlusion.meshes, Part::kBehind, scale);
  }
  Scissor(std::nullopt);
}

void Renderer::Impl::DrawPass(const figure::Stroke& stroke, GLsizei count, bool occluder_depth,
                              Part part, double scale) {
  const double width_px = stroke.width_pt * scale;
  if (width_px <= 0.0 || stroke.color.a <= 0.0) return;
  SetCommon(line, occluder_depth, part);
  // Lines thinner than a pixel are drawn one pixel wide with proportionally less alpha.
  const double half = std::max(0.5, 0.5 * width_px);
  gl.Uniform1f(line.Uniform("u_line_half_width_px"), static_cast<float>(half));
  gl.Uniform1f(line.Uniform("u_quad_half_width_px"), static_cast<float>(half) + kAaFringePx);
  gl.Uniform1f(line.Uniform("u_alpha_scale"), static_cast<float>(std::min(1.0, width_px)));
  SetColor(line, "u_color", stroke.color);
  float dash[figure::kMaxDashEntries] = {};
  const std::size_t dashes = std::min(stroke.dash_pt.size(), figure::kMaxDashEntries);
  for (std::size_t i = 0; i < dashes; ++i) dash[i] = static_cast<float>(stroke.dash_pt[i] * scale);
  gl.Uniform1i(line.Uniform("u_dash_count"), static_cast<GLint>(dashes));
  gl.Uniform1fv(line.Uniform("u_dash"), static_cast<GLsizei>(figure::kMaxDashEntries), dash);
  gl.Uniform1f(line.Uniform("u_dash_offset"), static_cast<float>(stroke.dash_offset_pt * scale));
  // A translucent stroke covers each sample at most once (no darker joins): the stencil
  // marks what this stroke has drawn.
  const bool translucent = stroke.color.a < 1.0;
  if (translucent) {
    if (stencil_ref == 255) {
      gl.ClearStencil(0);
      gl.Clear(GL_STENCIL_BUFFER_BIT);
      stencil_ref = 0;
    }
    gl.Enable(GL_STENCIL_TEST);
    gl.StencilFunc(GL_NOTEQUAL, ++stencil_ref, 0xFF);
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  }
  gl.DrawArrays(GL_LINE_STRIP_ADJACENCY, 0, count);
  if (translucent) gl.Disable(GL_STENCIL_TEST);
}

void Renderer::Impl::Draw(const figure::Polyline& polyline, const figure::Figure& figure,
                          const TargetFrame& frame) {
  DrawInParts(LineStrip(frame, polyline), kLineStride, polyline.view, polyline.stroke,
              polyline.behind, polyline.clip, figure, frame.px_per_pt());
}

void Renderer::Impl::DrawPass(const figure::MarkerStyle& style, GLsizei count, bool occluder_depth,
                              Part part, double scale) {
  const double radius = 0.5 * style.size_pt * scale;
  const double edge_half = 0.5 * style.edge_width_pt * scale;
  if (radius <= 0.0) return;
  SetCommon(marker, occluder_depth, part);
  gl.Uniform1i(marker.Uniform("u_shape"), static_cast<GLint>(style.shape));
  gl.Uniform1f(marker.Uniform("u_radius_px"), static_cast<float>(radius));
  gl.Uniform1f(marker.Uniform("u_edge_half_px"), static_cast<float>(edge_half));
  gl.Uniform1f(marker.Uniform("u_quad_half_px"),
               static_cast<float>(radius + edge_half) + kAaFringePx);
  SetColor(marker, "u_fill", style.fill);
  SetColor(marker, "u_edge", style.edge);
  gl.DrawArrays(GL_POINTS, 0, count);
}

void Renderer::Impl::Draw(const figure::MarkerSet& markers, const figure::Figure& figure,
                          const TargetFrame& frame) {
  DrawInParts(MarkerPoints(frame, markers), kMarkerStride, markers.view, markers.style,
              markers.behind, markers.clip, figure, frame.px_per_pt());
}

GlyphAtlas Renderer::Impl::BuildAtlas(const figure::Figure& figure, std::size_t first,
                                      std::size_t last, double scale) {
  std::set<GlyphKey> keys;
  for (std::size_t i = first; i < last; ++i) {
    if (const auto* t = std::get_if<figure::Text>(&figure.items[i])) {
      const long size = std::lround(t->size_pt * scale * 64.0);
      for (const figure::PlacedGlyph& g : fonts.Layout(t->font, t->utf8).glyphs) {
        keys.insert({t->font, g.glyph_index, size});
      }
    }
  }
  GlyphAtlas atlas(fonts, keys);
  atlas_texture = MakeTexture(gl);
  gl.ActiveTexture(GL_TEXTURE1);
  gl.BindTexture(GL_TEXTURE_2D, atlas_texture.get());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.width(), atlas.height(), 0, GL_RED, GL_UNSIGNED_BYTE,
                atlas.coverage().data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.ActiveTexture(GL_TEXTURE0);
  return atlas;
}

void Renderer::Impl::Draw(const figure::Text& label, const TargetFrame& frame,
                          const GlyphAtlas& atlas) {
  const double scale = frame.px_per_pt();
  const double size_px = label.size_pt * scale;
  const long size_26_6 = std::lround(size_px * 64.0);
  const figure::GlyphRun run = fonts.Layout(label.font, label.utf8);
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
  SetCommon(text, false, Part::kAll);
  gl.Uniform1i(text.Uniform("u_atlas"), 1);
  SetColor(text, "u_color", label.color);
  Upload(quads, {4});
  gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(quads.size() / 4));
}

void Renderer::Impl::Draw(const figure::Sphere& sphere, const figure::Figure& figure,
                          const TargetFrame& frame) {
  DrawTriangles(SphereTriangles(frame, sphere), sphere.fill, sphere.shading);
  if (sphere.outline) Draw(SphereOutline(figure, frame, sphere), figure, frame);
}

void Renderer::Impl::Draw(const figure::Mesh& m, const TargetFrame& frame) {
  DrawTriangles(MeshTriangles(frame, m), m.fill, m.shading);
}

Renderer::Renderer(RenderContext& context, const std::filesystem::path& font_directory)
    : impl_(std::make_unique<Impl>(context, font_directory)) {}

Renderer::~Renderer() = default;

const figure::FontSet& Renderer::fonts() const { return impl_->fonts; }

// Items [first, last) in order, premultiplied-alpha blending, with an atlas of their glyphs.
void Renderer::Impl::DrawItems(const figure::Figure& figure, const TargetFrame& frame,
                               std::size_t first, std::size_t last) {
  const GlyphAtlas atlas = BuildAtlas(figure, first, last, px_per_pt);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied colour
  for (std::size_t i = first; i < last; ++i) {
    std::visit(
        [&](const auto& it) {
          using T = std::decay_t<decltype(it)>;
          if constexpr (std::is_same_v<T, figure::Text>) {
            Draw(it, frame, atlas);
          } else if constexpr (std::is_same_v<T, figure::Mesh>) {
            Draw(it, frame);
          } else {
            Draw(it, figure, frame);
          }
        },
        figure.items[i]);
  }
  gl.Disable(GL_BLEND);
}

figure::Image Renderer::Render(const figure::Figure& figure, const RenderOptions& options,
                               RenderTimings* timings) {
  figure::ValidateFigure(figure);
  const RenderPlan plan = PlanRender(figure, options);
  const PixelSize page = plan.page;
  const int factor = plan.supersample;
  const bool layered = plan.static_layer;
  Impl& r = *impl_;
  r.context.MakeCurrent();
  const Clock::time_point start = Clock::now();
  r.EnsureFramebuffers(page, options.msaa_samples, factor);
  r.px_per_pt = figure.page.PixelsPerPoint() * factor;
  const TargetFrame frame(figure, r.px_per_pt);
  GlApi& gl = r.gl;
  gl.Viewport(0, 0, page.width * factor, page.height * factor);
  gl.Disable(GL_BLEND);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Disable(GL_STENCIL_TEST);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.DepthMask(GL_TRUE);
  const figure::StaticLayer& layer = figure.static_layer;
  const bool reuse_layer = layered && r.layer_cache.Holds(layer);
  if (!layered) r.layer_cache.Release();  // its memory is not counted for this render
  if (!reuse_layer) {
    r.layer_cache.Forget();
    // The items after a static layer add no occluders (ValidateFigure): a kept layer's
    // occluder depth is this figure's.
    r.DrawOccluders(figure, frame);
    gl.Check("drawing the occluders");
  }

  gl.BindFramebuffer(GL_FRAMEBUFFER, r.buffers.msaa.framebuffer.get());
  if (reuse_layer) {
    r.stencil_ref = r.layer_cache.Restore(gl, r.buffers);
  } else {
    const Rgba& bg = figure.page.background;
    gl.ClearColor(static_cast<float>(bg.r * bg.a), static_cast<float>(bg.g * bg.a),
                  static_cast<float>(bg.b * bg.a), static_cast<float>(bg.a));
    gl.ClearDepth(1.0);
    gl.ClearStencil(0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    r.stencil_ref = 0;
  }
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, r.buffers.occluder_depth.get());
  if (!layered) {
    r.DrawItems(figure, frame, 0, figure.items.size());
  } else {
    if (!reuse_layer) {
      r.DrawItems(figure, frame, 0, layer.items);
      r.layer_cache.Keep(gl, r.buffers, layer, r.stencil_ref);
    }
    r.DrawItems(figure, frame, layer.items, figure.items.size());
  }
  gl.Check("drawing the figure");

  r.resolver.Resolve(r.buffers);
  gl.Finish();
  gl.Check("resolving the samples");
  const Clock::time_point drawn = Clock::now();
  figure::Image image = ReadBack(gl, r.buffers);
  const Clock::time_point read = Clock::now();
  if (timings != nullptr) {
    *timings = {Seconds(start, drawn), Seconds(drawn, read), factor,
                reuse_layer,           page.width,           page.height};
  }
  return image;
}

}  // namespace gyrophase::render
