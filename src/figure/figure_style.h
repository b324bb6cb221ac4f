#pragma once
// Figure styles and page sizes shared by the figure builders (portrait, spin-up plot, later the
// animation insets).
//
// Two styles:
// - paper: monochrome and print-ready. Classes of curves differ by dash pattern and weight, the
//   sphere is a clean outline on white, the far side of the sphere is a lighter grey.
// - color: the Okabe–Ito palette (figure/color.h, safe under the common colour-vision
//   deficiencies), a lightly shaded sphere, the far side faded.
// All lengths are in points (1/72 in): at the journal sizes (3.5 in single column, 7 in double)
// text is 7–8 pt, as journals ask, at every dpi.

#include <optional>
#include <string>
#include <string_view>

#include "figure/figure.h"

namespace gyrophase::figure {

inline constexpr double kSingleColumnIn = 3.5;  // journal single-column width
inline constexpr double kDoubleColumnIn = 7.0;  // journal double-column width
inline constexpr double kDefaultDpi = 300.0;

enum class StyleName { kPaper, kColor };

// "paper" or "color"; anything else throws InputError naming the value and the choices.
StyleName ParseStyleName(std::string_view name);
const char* ToString(StyleName name);

// A curve drawn where visible (`front`) and where an opaque surface hides it (`behind`; empty:
// hidden parts are not drawn).
struct CurveStyle {
  Stroke front;
  std::optional<Stroke> behind;
};

struct MarkerLook {
  MarkerStyle front;
  std::optional<MarkerStyle> behind;
};

struct TextStyle {
  double label_pt = 8.0;       // axis labels, body-axis names
  double tick_label_pt = 7.0;  // tick labels, legend entries, annotations
  double number_pt = 9.0;      // the "1", "2", "3" labels of the portrait
};

struct PortraitLook {
  Rgba sphere_fill = kWhite;
  Shading sphere_shading;
  Stroke sphere_outline;
  CurveStyle separatrix;  // the figure-eights "1" (and heteroclinic separatrices)
  CurveStyle about_min;   // closed orbits around a minimum of U2 ("2")
  CurveStyle about_max;   // closed orbits around a maximum of U2 ("2")
  CurveStyle seam;        // tennis-ball seam orbits ("3")
  MarkerLook minimum;     // equilibria
  MarkerLook maximum;
  MarkerLook saddle;
  MarkerLook flow_arrow;  // direction of motion along orbits
  CurveStyle body_axis;   // x, y, z outside the sphere
  CurveStyle unbalance;   // d outside the sphere
  Rgba unbalance_label = kBlack;
};

struct PlotLook {
  Stroke frame;  // the axes box and ticks
  double major_tick_pt = 3.5;
  double minor_tick_pt = 2.0;
  Stroke curve;  // Im N1(jΩ)
  Stroke zero_line;
  Rgba spin_up_band = kWhite;
  Rgba braking_band = kWhite;
  MarkerStyle stable_speed;    // filled
  MarkerStyle unstable_speed;  // hollow
};

struct FigureStyle {
  StyleName name = StyleName::kPaper;
  Rgba background = kWhite;
  Rgba ink = kBlack;        // text, frames
  Rgba muted_ink = kBlack;  // secondary text (band names, legend frames)
  TextStyle text;
  PortraitLook portrait;
  PlotLook plot;
};

FigureStyle MakeStyle(StyleName name);

// A page size in inches from text: "3.5in", "89mm", "8.9cm", "252pt" (square), or
// "WxH" with one unit at the end or on both numbers ("7x5in", "7inx5in", "180x120mm").
// Throws InputError naming the text and the accepted forms for anything else, and for sizes
// that are not positive and finite.
struct PageSizeIn {
  double width_in = kSingleColumnIn;
  double height_in = kSingleColumnIn;
};
PageSizeIn ParsePageSize(std::string_view text);

}  // namespace gyrophase::figure
