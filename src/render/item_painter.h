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
// Coordinates are render-target pixels (TargetFrame).
//
// Drawing is recorded, then replayed: Record turns items into a DrawList (the vertex streams
// uploaded once, each draw's program, uniforms and state), and Replay issues it into the bound
// framebuffer for one band of the target (renderer.h draws a large target band by band, the
// same list each time). A DrawList owns its buffers and glyph atlas; it is valid while the
// painter that recorded it is.

#include <cstddef>
#include <functional>
#include <initializer_list>
#include <optional>
#include <utility>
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

// Rows [y0, y0 + rows) of the render target, over its whole width (target pixels, bottom up).
struct Band {
  int y0 = 0;
  int rows = 0;
};

class ItemPainter;

// Recorded draws of items (ItemPainter::Record). Its buffers go back to the painter's pool
// when it is destroyed (an animation's next frame uploads into them again).
class DrawList {
 public:
  DrawList() = default;
  DrawList(DrawList&& other) noexcept { *this = std::move(other); }
  DrawList& operator=(DrawList&& other) noexcept {
    std::swap(commands_, other.commands_);
    std::swap(buffers_, other.buffers_);
    std::swap(atlas_, other.atlas_);
    std::swap(px_per_pt_, other.px_per_pt_);
    std::swap(pool_, other.pool_);
    return *this;
  }
  ~DrawList() {
    if (pool_ != nullptr)
      for (GlName& buffer : buffers_) pool_->push_back(std::move(buffer));
  }

 private:
  friend class ItemPainter;
  struct Command {
    const Program* program = nullptr;
    bool occluder_depth = false;  // u_occlusion
    Part part = Part::kAll;
    std::size_t buffer = 0;  // into buffers
    std::vector<int> attributes;
    std::optional<std::size_t> indices;  // into buffers: an element array (GL_UNSIGNED_INT)
    GLenum mode = GL_TRIANGLES;
    GLsizei count = 0;
    std::optional<figure::Rect> clip;  // page points, as the item gives it
    bool clear_stencil = false;        // clear the whole stencil to 0 first
    std::function<void()> state;       // the kind's own uniforms and GL state
    std::function<void()> after;       // undoes `state`
  };
  std::vector<Command> commands_;
  std::vector<GlName> buffers_;
  GlName atlas_;  // glyph coverage (texture unit 1 while replaying); none without text
  double px_per_pt_ = 1.0;
  std::vector<GlName>* pool_ = nullptr;  // the recording painter's
};

class ItemPainter {
 public:
  // Compiles the line, marker, mesh and text programs in `gl`'s context (which must stay alive
  // and current); `fonts` lays out the text and must outlive the painter.
  ItemPainter(const GlApi& gl, const figure::FontSet& fonts);

  // The render target's size in pixels (the shaders' u_target_px) for the replays that follow.
  void SetTarget(int width_px, int height_px) {
    target_width_ = width_px;
    target_height_ = height_px;
  }

  // The stencil reference of the last translucent stroke recorded: each one draws with the
  // next (the list clears the stencil when it would pass 255). Set it to 0 when the replay
  // starts on a cleared stencil, or to the reference kept with stencil contents restored
  // (StaticLayerCache), before recording.
  int stencil_ref() const { return stencil_ref_; }
  void set_stencil_ref(int ref) { stencil_ref_ = ref; }

  // The depth of the figure's meshes (the opaque surfaces that lines and markers look up), to
  // be replayed over the whole target into the occluder framebuffer, its depth cleared to 1.
  DrawList RecordOccluders(const figure::Figure& figure, const TargetFrame& frame);

  // Items [first, last) in order, with an atlas of their glyphs.
  DrawList Record(const figure::Figure& figure, const TargetFrame& frame, std::size_t first,
                  std::size_t last);

  // Issues `list` into the bound framebuffer, whose viewport must be `band` (0, 0, target
  // width, band.rows), with premultiplied-alpha blending; the occluder depth texture is
  // expected on texture unit 0. Leaves blending, depth test, stencil test and scissor off.
  void Replay(const DrawList& list, const Band& band) const;

 private:
  // A buffer of `list` (from the pool, else new) holding `data` as `target`; its index.
  std::size_t Upload(DrawList& list, GLenum target, const void* data, std::size_t bytes) const;
  std::size_t Upload(DrawList& list, const std::vector<float>& vertices) const;  // vertex array
  // A new command of `list`: `count` vertices of `buffer` (its attributes of the given sizes,
  // interleaved) drawn as `mode` by `program`; the rest of the command at its defaults.
  DrawList::Command& NewCommand(DrawList& list, const Program& program, GLenum mode,
                                std::size_t buffer, std::initializer_list<int> attribute_sizes,
                                GLsizei count) const;
  void SetColor(const Program& program, const char* name, const figure::Rgba& color) const;
  void SetCommon(const Program& program, bool occluder_depth, Part part, const Band& band) const;
  void Scissor(const std::optional<figure::Rect>& clip, double px_per_pt, const Band& band) const;
  GlyphAtlas BuildAtlas(DrawList& list, const figure::Figure& figure, std::size_t first,
                        std::size_t last, double px_per_pt) const;

  void AddTriangles(DrawList& list, const TriangleMesh& triangles, const figure::Rgba& fill,
                    const figure::Shading& shading) const;
  template <class Style>
  void AddInParts(DrawList& list, const std::vector<float>& stream, int stride, int view,
                  const Style& style, const std::optional<Style>& behind,
                  const std::optional<figure::Rect>& clip, const figure::Figure& figure,
                  double px_per_pt);
  void AddPass(DrawList& list, const figure::Stroke& stroke, std::size_t buffer, GLsizei count,
               bool occluder_depth, Part part, const std::optional<figure::Rect>& clip,
               double px_per_pt);
  void AddPass(DrawList& list, const figure::MarkerStyle& style, std::size_t buffer, GLsizei count,
               bool occluder_depth, Part part, const std::optional<figure::Rect>& clip,
               double px_per_pt) const;

  void Add(DrawList& list, const figure::Polyline& line, const figure::Figure& figure,
           const TargetFrame& frame);
  void Add(DrawList& list, const figure::MarkerSet& markers, const figure::Figure& figure,
           const TargetFrame& frame);
  void Add(DrawList& list, const figure::Text& text, const TargetFrame& frame,
           const GlyphAtlas& atlas) const;
  // `depth_read_later`: a mesh or sphere follows in the figure (it tests this one's depth).
  void Add(DrawList& list, const figure::Sphere& sphere, const figure::Figure& figure,
           const TargetFrame& frame, bool depth_read_later);
  void Add(DrawList& list, const figure::Mesh& mesh, const TargetFrame& frame) const;

  const GlApi& gl_;
  const figure::FontSet& fonts_;
  Program line_, marker_, mesh_, text_;
  GlName vertex_array_;
  mutable std::vector<GlName> pool_;  // buffers of destroyed lists
  int target_width_ = 0;
  int target_height_ = 0;
  int stencil_ref_ = 0;
};

}  // namespace gyrophase::render
