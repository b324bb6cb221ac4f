#pragma once
// A figure description: plain data saying what to draw, built by numerics-free figure builders
// and drawn by a renderer (src/render/) that computes nothing but pixels. The same description
// could go to a vector backend.
//
// Frames and units
// - The page is width_in × height_in inches at `dpi`. Lengths on the page (positions, line
//   widths, marker and font sizes, dash lengths) are in points (1 pt = 1/72 in), so a figure
//   looks the same at every resolution. Page coordinates have their origin at the bottom-left
//   corner, x to the right, y up (as in PDF).
// - A View maps a 3D world (e.g. body axes with the unit kinetic-moment sphere) orthographically
//   into a viewport rectangle of the page; see view.h for the exact formulas.
// - Each item names its frame: `view == kPageFrame` for page points (z ignored), otherwise the
//   index of a view in Figure::views.
// Items are drawn in the order given (painter's order). Opaque surfaces (spheres, meshes) hide
// the parts of lines and markers of the same view that lie behind them; those parts are drawn in
// the item's `behind` style, or not at all when it is empty.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "figure/color.h"

namespace gyrophase::figure {

using Point = Eigen::Vector3d;

inline constexpr int kPageFrame = -1;
inline constexpr std::size_t kMaxDashEntries = 8;

struct Page {
  double width_in = 3.5;  // single column; 7 for double column
  double height_in = 3.5;
  double dpi = 300.0;
  Rgba background = kWhite;

  double PixelsPerPoint() const { return dpi / 72.0; }
  double WidthPt() const { return 72.0 * width_in; }
  double HeightPt() const { return 72.0 * height_in; }
};

// A page-frame rectangle in points; (x, y) is its bottom-left corner.
struct Rect {
  double x = 0.0;
  double y = 0.0;
  double width = 0.0;
  double height = 0.0;
};

// Orthographic camera looking at `target` from the unit direction
//   e = (cos el · cos az, cos el · sin az, sin el)          (toward the viewer)
// with screen right r = (−sin az, cos az, 0) and screen up u = e × r. A world sphere of radius
// `half_extent` around the target just fits the shorter side of the viewport.
struct Camera {
  double azimuth_deg = 30.0;
  double elevation_deg = 20.0;
  Point target = Point::Zero();
  double half_extent = 1.25;
};

struct View {
  Camera camera;
  Rect viewport;
};

struct Stroke {
  Rgba color = kBlack;
  double width_pt = 1.0;
  // Dash pattern, alternating on and off lengths in points along the curve (at most
  // kMaxDashEntries); empty: solid.
  std::vector<double> dash_pt;
  double dash_offset_pt = 0.0;
};

// A polyline with miter joins (bevelled where the turn is sharper than 120°) and butt caps.
struct Polyline {
  std::vector<Point> points;
  int view = kPageFrame;
  bool closed = false;
  Stroke stroke;
  std::optional<Stroke> behind;  // parts hidden by opaque surfaces; empty: not drawn
  std::optional<Rect> clip;      // page-frame clip rectangle
  std::string id;                // what the curve is, for the layout audit (layout_audit.h)
};

enum class MarkerShape { kCircle, kSquare, kDiamond, kTriangleUp, kTriangleDown, kArrowHead };

struct MarkerStyle {
  MarkerShape shape = MarkerShape::kCircle;
  double size_pt = 5.0;  // diameter of the circle circumscribing the shape
  Rgba fill = kBlack;    // alpha 0 (or the background colour) for a hollow marker
  Rgba edge = kBlack;
  double edge_width_pt = 0.0;
};

// Markers of one style. kArrowHead points along `directions[i]` (same frame as the position,
// projected onto the page; an empty vector or a zero direction points along page +x).
struct MarkerSet {
  std::vector<Point> positions;
  std::vector<Point> directions;  // empty, or one per position
  int view = kPageFrame;
  MarkerStyle style;
  std::optional<MarkerStyle> behind;
  std::optional<Rect> clip;
  std::string id;  // what the markers are, for the layout audit (layout_audit.h)
};

enum class HAlign { kLeft, kCenter, kRight };
// kTop and kMiddle refer to the font's cap height, kBottom to its descender.
enum class VAlign { kBaseline, kBottom, kMiddle, kTop };
enum class Font { kSans, kSansOblique, kSerif, kSerifItalic };

// One line of UTF-8 text. Its anchor is projected first (page or view frame), then moved by the
// offset (points), then the text is aligned to it and rotated about it (counter-clockwise).
// Text is never hidden by surfaces.
struct Text {
  std::string utf8;
  Point anchor = Point::Zero();
  int view = kPageFrame;
  double offset_x_pt = 0.0;
  double offset_y_pt = 0.0;
  double size_pt = 8.0;
  Rgba color = kBlack;
  HAlign halign = HAlign::kLeft;
  VAlign valign = VAlign::kBaseline;
  double rotation_deg = 0.0;
  Font font = Font::kSans;
  std::string names;  // the Polyline::id this text labels (it may lie on it), or empty
};

// Lambert shading with the light fixed in the camera frame (right, up, toward the viewer), so a
// surface looks the same from every camera: colour = fill · (ambient + diffuse · max(0, n·l)).
struct Shading {
  double ambient = 0.72;
  double diffuse = 0.3;
  Eigen::Vector3d light_camera{-0.4, 0.55, 0.73};
};

// An opaque shaded sphere, optionally outlined along its silhouette.
struct Sphere {
  Point center = Point::Zero();
  double radius = 1.0;
  int view = 0;
  Rgba fill = kWhite;
  Shading shading;
  std::optional<Stroke> outline;
};

// An opaque shaded triangle mesh; normals per vertex (need not be unit length).
struct Mesh {
  std::vector<Point> positions;
  std::vector<Point> normals;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  int view = 0;
  Rgba fill = kWhite;
  Shading shading;
};

using Item = std::variant<Polyline, MarkerSet, Text, Sphere, Mesh>;

// Items that stay the same from figure to figure (an animation's background), so that a
// renderer may draw them once. A builder of such figures puts those items first and says how
// many there are (`items`); the owner of the family of figures (an animation) gives them a
// nonzero `key`, promising that every figure with that key has the same page, the same views
// and the same first `items` items, and that the items after them add no Sphere or Mesh (they
// do not change what hides what). A figure with a key is drawn as two layers — its first
// `items` items, then the rest — whether the renderer reuses the first layer's samples or
// draws them anew, so its pixels do not depend on what the renderer drew before. Keys come
// from NewStaticLayerKey(), one per family.
struct StaticLayer {
  std::uint64_t key = 0;  // 0: no promise, drawn in one layer
  std::size_t items = 0;  // the leading items that stay the same
};

// A key no other StaticLayer of this process has (thread-safe).
std::uint64_t NewStaticLayerKey();

struct Figure {
  Page page;
  std::vector<View> views;
  std::vector<Item> items;
  // What the builder had to leave out or change for the page (e.g. a legend with no room),
  // in words for the user; the CLI prints each as a note on stderr. Not drawn.
  std::vector<std::string> notes;
  StaticLayer static_layer;
};

// Throws InputError naming the offending field when the description cannot be drawn: a page
// size or dpi that is not positive and finite, a view index out of range, non-finite
// coordinates, negative widths or sizes, a dash pattern with an odd count or non-positive
// lengths, a mesh with missing normals or triangle indices out of range, a static layer of more
// items than the figure has or followed by a Sphere or Mesh.
void ValidateFigure(const Figure& figure);

// Whether every colour of the figure (the page's background, every stroke, marker fill and
// edge, text, sphere and mesh fill, drawn or behind) has R = G = B: the paper style's figures.
// The renderer's operations treat the three channels alike, so such a figure renders to grey
// pixels (a PNG of one grey channel).
bool AllColoursGrey(const Figure& figure);

}  // namespace gyrophase::figure
