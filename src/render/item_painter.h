#pragma once
// Draws figure items into the bound framebuffer, one function per item kind, with the shader
// programs and vertex buffers it owns (pipeline steps 1 and 2 of renderer.h):
//   - polylines: GL_LINE_STRIP_ADJACENCY streams (target_geometry.h) widened into screen-space
//     quads with mitred joins, analytic edge coverage and dashes; lines thinner than a pixel are
//     drawn one pixel wide with proportionally less alpha, and a translucent stroke covers each
//     sample at most once (the stencil marks what it has drawn);
//   - markers: signed-distance shapes on a screen-aligned square about each point;
//   - spheres and meshes: Lambert-shaded triangles, depth-tested (GL_LESS);
//   - text: quads from a glyph atlas of the drawn items' glyphs, origins on whole pixels.
// Lines and markers of a view with opaque surfaces are drawn in two passes: the part in front
// of them in the item's style, then the part behind in its `behind` style (if any); spheres are
// decided analytically per vertex, meshes through the occluder depth texture on unit 0.
// Coordinates are render-target pixels (TargetFrame); no vertex stream or glyph atlas is kept
// from one DrawItems to the next.

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <vector>

#include "figure/figure.h"
#include "figure/text_layout.h"
#include "render/gl_resources.h"
#include "render/glyph_atlas.h"
#include "render/target_geometry.h"

namespace gyrophase::render {

// Which part of a line or marker set a pass draws: the shaders' u_part (common.glsl).
enum class Part : GLint {
  kAll = 0,      // the whole item (its view has no opaque surface)
  kInFront = 1,  // what no opaque surface hides
  kBehind = 2,   // what an opaque surface hides
};

class ItemPainter {
 public:
  // Compiles the line, marker, mesh and text programs in `gl`'s context (which must stay alive
  // and current); `fonts` lays out the text and must outlive the painter.
  ItemPainter(const GlApi& gl, const figure::FontSet& fonts);

  // The render target's size in pixels (the shaders' u_target_px) for the draws that follow.
  void SetTarget(int width_px, int height_px) {
    target_width_ = width_px;
    target_height_ = height_px;
  }

  // The stencil reference of the last translucent stroke: each one draws with the next (the
  // stencil is cleared when it would pass 255). Set it to 0 after clearing the stencil, or to
  // the reference kept with stencil contents restored (StaticLayerCache).
  int stencil_ref() const { return stencil_ref_; }
  void set_stencil_ref(int ref) { stencil_ref_ = ref; }

  // Clears `occluder`'s depth to 1 and draws the depth of the figure's meshes into it (the
  // opaque surfaces that lines and markers look up); leaves it bound as GL_FRAMEBUFFER.
  void DrawOccluders(const figure::Figure& figure, const TargetFrame& frame,
                     const GlName& occluder);

  // Items [first, last) in order into the bound framebuffer, premultiplied-alpha blending,
  // with an atlas of their glyphs (on texture unit 1); the occluder depth texture is expected
  // on texture unit 0.
  void DrawItems(const figure::Figure& figure, const TargetFrame& frame, std::size_t first,
                 std::size_t last);

 private:
  void Upload(const std::vector<float>& vertices, std::initializer_list<int> attribute_sizes);
  void SetColor(const Program& program, const char* name, const figure::Rgba& color) const;
  void SetCommon(const Program& program, bool occluder_depth, Part part) const;
  void Scissor(const std::optional<figure::Rect>& clip, double px_per_pt) const;
  GlyphAtlas BuildAtlas(const figure::Figure& figure, std::size_t first, std::size_t last,
                        double px_per_pt);

  void DrawTriangles(const TriangleMesh& triangles, const figure::Rgba& fill,
                     const figure::Shading& shading);
  template <class Style>
  void DrawInParts(const std::vector<float>& stream, int stride, int view, const Style& style,
                   const std::optional<Style>& behind, const std::optional<figure::Rect>& clip,
                   const figure::Figure& figure, double px_per_pt);
  void DrawPass(const figure::Stroke& stroke, GLsizei count, bool occluder_depth, Part part,
                double px_per_pt);
  void DrawPass(const figure::MarkerStyle& style, GLsizei count, bool occluder_depth, Part part,
                double px_per_pt);

  void Draw(const figure::Polyline& line, const figure::Figure& figure, const TargetFrame& frame);
  void Draw(const figure::MarkerSet& markers, const figure::Figure& figure,
            const TargetFrame& frame);
  void Draw(const figure::Text& text, const TargetFrame& frame, const GlyphAtlas& atlas);
  void Draw(const figure::Sphere& sphere, const figure::Figure& figure, const TargetFrame& frame);
  void Draw(const figure::Mesh& mesh, const TargetFrame& frame);

  const GlApi& gl_;
  const figure::FontSet& fonts_;
  Program line_, marker_, mesh_, text_;
  GlName vertex_array_, vertex_buffer_, index_buffer_;
  GlName atlas_texture_;
  int target_width_ = 0;
  int target_height_ = 0;
  int stencil_ref_ = 0;
};

}  // namespace gyrophase::render
