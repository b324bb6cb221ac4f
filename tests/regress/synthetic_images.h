#pragma once
// Synthetic figures for the regression tests: anti-aliased lines, circles and text drawn
// here (not by gyrophase's renderer), so that the tests know exactly what changed and where.

#include <array>
#include <cstdint>
#include <string>

#include "regress/image.h"

namespace gyrophase::regress::testing {

using Colour = std::array<std::uint8_t, 3>;
inline constexpr Colour kBlack = {0, 0, 0};
inline constexpr Colour kRed = {200, 30, 30};
inline constexpr Colour kBlue = {30, 60, 200};

figure::Image Canvas(int width, int height);

// A stroke of `width_px` along the segment (x0, y0)-(x1, y1), pixel centres at (x + ½, y + ½);
// coverage of a pixel = clamp(width/2 + ½ − distance, 0, 1), blended over the canvas.
void DrawLine(figure::Image& image, double x0, double y0, double x1, double y1, double width_px,
              const Colour& colour);
// A circle of radius r stroked with width_px.
void DrawCircle(figure::Image& image, double cx, double cy, double r, double width_px,
                const Colour& colour);
// UTF-8 text in DejaVu Sans (FreeType, unhinted), baseline starting at (x, y).
void DrawText(figure::Image& image, const std::string& text, int x, int y, int size_px,
              const Colour& colour);

// The base test figure: a frame, axes, an "orbit" (circle), a separatrix-like pair of lines
// and a label; the parameters change one element each.
struct FigureVariant {
  double orbit_dx = 0.0;  // px
  Colour orbit_colour = kBlue;
  std::string label = "U = 0.50";
};
inline constexpr int kFigureWidth = 320;
inline constexpr int kFigureHeight = 240;
// Where the elements are (for the tests' expected bounding boxes).
inline constexpr double kOrbitX = 200, kOrbitY = 120, kOrbitR = 50, kOrbitWidth = 2;
inline constexpr int kLabelX = 20, kLabelY = 40, kLabelSize = 18;

figure::Image TestFigure(const FigureVariant& variant = {});

}  // namespace gyrophase::regress::testing
