#pragma once
// Command-line options shared by the commands that write figures (portrait, spinup, ...), and
// the one function that renders a figure and writes it as a PNG.
//
//   -o, --output FILE.png        the figure (written atomically: a temporary file beside the
//                                target, renamed over it; nothing is left on failure)
//   --size 3.5in | 7x5in | 89mm  page size (in, mm, cm, pt); with --dpi (default 300)
//   --width W --height H         pixel size instead; without --dpi the page keeps the
//                                default width in inches and dpi = W / width, so the layout
//                                (line weights, text) is the default one at any pixel count
//   --dpi D                      resolution (dots per inch)
//   --style paper|color          monochrome print style, or the Okabe–Ito colour style
//   --view AZ,EL                 camera azimuth and elevation in degrees (3D figures)
//   --backend osmesa|egl|auto    off-screen OpenGL backend
//   --max-framebuffer-mib N      limit on the renderer's framebuffer memory (default 1024)
//   --no-legend, --no-labels     (portrait) leave out the legend, the class labels 1, 2, 3
//
// A figure's notes (figure.h: what the builder left out for lack of room) are printed to
// stderr as "gyrophase: note: ..." when it is written.
//
// Usage in a command (e.g. portrait_command.cpp):
//   auto figure_args = std::make_shared<FigureCliOptions>();
//   AddFigureOptions(*cmd, *figure_args, kPortraitFigureDefaults);
//   ... in the callback, before any expensive work:
//   const FigureSettings settings = ResolveFigureOptions(*figure_args, kPortraitFigureDefaults);
//   FigureOutput output(settings);   // checks that the target can be written
//   ... then
//   output.Write(plot::PortraitFigure(portrait, PortraitFigureOptionsFrom(settings)),
//                FigureProvenance("portrait", scene_path, settings));
//
// Errors: every bad value throws InputError (exit status 2) naming the option, the value and
// what is allowed, before anything is computed or written.

#include <CLI/CLI.hpp>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "io/atomic_output.h"
#include "io/png.h"
#include "model/scene.h"
#include "plot/portrait_figure.h"
#include "plot/spinup_figure.h"
#include "render/context.h"
#include "render/renderer.h"

namespace gyrophase::cli {

// What a command's figure looks like when no option says otherwise.
struct FigureDefaults {
  const char* output = nullptr;  // default -o (nullptr: no figure unless -o is given)
  double width_in = figure::kSingleColumnIn;
  double height_in = figure::kSingleColumnIn;
  bool has_view = false;  // offers --view
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;
  bool has_legend = false;  // offers --no-legend and --no-labels (the portrait's legend, 1 2 3)
};

// `gyrophase portrait`: portrait.png in the current directory, 3.5 in square, the default view.
inline constexpr FigureDefaults kPortraitFigureDefaults{"portrait.png",
                                                        figure::kSingleColumnIn,
                                                        figure::kSingleColumnIn,
                                                        true,
                                                        plot::kPortraitAzimuthDeg,
                                                        plot::kPortraitElevationDeg,
                                                        true};
// `gyrophase spinup`: a figure only with -o, 3.5 in × 2.6 in.
inline constexpr FigureDefaults kSpinupFigureDefaults{
    nullptr, figure::kSingleColumnIn, plot::kSpinUpHeightIn, false, 0.0, 0.0};

// The options as parsed (unvalidated).
struct FigureCliOptions {
  std::optional<std::string> output;
  std::optional<std::string> size;
  std::optional<int> width_px;
  std::optional<int> height_px;
  std::optional<double> dpi;
  std::string style = "paper";
  std::optional<std::string> view;
  std::string backend = "auto";
  std::size_t max_framebuffer_mib = render::RenderOptions{}.max_framebuffer_mib;
  bool no_legend = false;
  bool no_labels = false;
};

void AddFigureOptions(CLI::App& command, FigureCliOptions& options, const FigureDefaults& defaults);

// Validated settings.
struct FigureSettings {
  std::optional<std::string> output;  // empty: the command writes no figure
  figure::StyleName style_name = figure::StyleName::kPaper;
  figure::FigureStyle style;
  double width_in = figure::kSingleColumnIn;
  double height_in = figure::kSingleColumnIn;
  double dpi = figure::kDefaultDpi;
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;
  render::Backend backend = render::Backend::kAuto;
  render::RenderOptions render;
  bool legend = true;        // the portrait's legend
  bool class_labels = true;  // the portrait's labels 1, 2, 3

  // "style=paper size=3.5x3.5in dpi=300 px=1050x1050 view=35,22" (and " legend=off",
  // " labels=off" when so): for PNG text chunks.
  std::string Describe() const;
};

// Throws InputError for: a page size or dpi that is not positive and finite, a pixel size below
// 1 px, a figure whose framebuffers (4x MSAA, no supersampling) would exceed
// --max-framebuffer-mib, an unknown style or backend, a view that is not "AZ,EL" with
// −90 <= EL <= 90, and a .png output whose extension is not .png.
FigureSettings ResolveFigureOptions(const FigureCliOptions& options,
                                    const FigureDefaults& defaults);

// Builder options with the settings' style, page and view.
plot::PortraitFigureOptions PortraitFigureOptionsFrom(const FigureSettings& settings);
plot::SpinUpFigureOptions SpinUpFigureOptionsFrom(const FigureSettings& settings);

// PNG text chunks: Software (gyrophase version), the command, the scene's name and the SHA-256
// of its text (Scene::sha256: the file's bytes, or the built-in default scene's), the figure
// settings and the
// render options. Never a timestamp or a host name.
std::vector<io::PngText> FigureProvenance(const std::string& command, const Scene& scene,
                                          const FigureSettings& settings);

// The target of a figure, claimed before the work: the constructor checks that the output can
// be written (directory exists and is writable, target not a directory), so that a bad path
// fails fast; Write renders with the chosen backend, encodes the PNG into a temporary file
// beside the target and renames it over the target.
class FigureOutput {
 public:
  explicit FigureOutput(const FigureSettings& settings);
  void Write(const figure::Figure& figure, const std::vector<io::PngText>& text);
  // After Write: "Figure: FILE (W x H px, w x h in at D dpi)\n", for the command's report.
  std::string Written() const;

 private:
  const FigureSettings& settings_;
  AtomicFile file_;
};

}  // namespace gyrophase::cli
