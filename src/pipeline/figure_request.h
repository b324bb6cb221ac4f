#pragma once
// A figure request: everything that decides a figure's pixels, in the one option vocabulary of
// the commands that write figures (portrait, spinup, animate, and the demo figure of the golden
// sets). A command line (`gyrophase portrait --dpi 100 --camera 30,20`) and a golden-manifest
// case (`kind = "portrait"`, `options = { dpi = 100, camera = "30,20" }`) are parsed by the same
// ParseFigureRequest, so a manifest case is exactly a command line's figure.
//
// The options (FigureOptionSpecs(): name, the commands that take it, its help; defaults come
// from DefaultFigureRequest and are stated nowhere else):
//   page      size (3.5in | 7x5in | 89mm | 10cm | 252pt), or width/height in pixels; dpi; style
//             (paper | color). With width/height and no dpi the page keeps the command's
//             default size in inches along the given side and dpi = pixels / inches, so the
//             layout (line weights, text) is the default one at any pixel count.
//   camera    AZ,EL in degrees, −90 <= EL <= 90 (portrait, animate)
//   render    backend (osmesa | egl | auto), max-framebuffer-mib
//   portrait  orbits (per family) or levels (U1,U2,...), projection (orthographic |
//             two-hemispheres | equal-area), no-legend, no-labels
//   spinup    log-omega, omega-min, omega-max (rad/s), torque-scale (auto, linear, symlog)
//   animate   view (nutation | drift | spinup | compare), fps, duration (s), periods or t-end
//             (s), from and from2 (x,y,z), still (a frame index)
//
// Errors: InputError naming where the option was written (nothing on the command line,
// "FILE:LINE:COLUMN: case 'NAME'" in a manifest), the option as written there ("--dpi" or
// "dpi"), its value and what is allowed. An option the command does not take, two options that
// exclude each other (size with width/height, orbits with levels, periods with t-end; from2
// without view compare) and a figure whose framebuffers would exceed max-framebuffer-mib are
// errors too, before anything is computed.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "figure/figure_style.h"
#include "pipeline/animation.h"
#include "plot/portrait_figure.h"
#include "render/context.h"
#include "render/renderer.h"

namespace gyrophase {

enum class FigureCommand { kPortrait, kSpinUp, kAnimate, kDemo, kSweep };
// "portrait", "spinup", "animate", "demo": the command's name and the manifest case kind;
// "sweep": the atlas of `gyrophase sweep --plot` (page options only; not a manifest case kind).
const char* ToString(FigureCommand command);
std::optional<FigureCommand> ParseFigureCommand(std::string_view name);

// One option of the vocabulary.
struct FigureOptionSpec {
  const char* name;        // without dashes: "dpi", "no-legend"
  const char* value_name;  // "D", "AZ,EL"; nullptr for a flag
  const char* help;        // one line; the default is appended from DefaultFigureRequest
  bool portrait, spinup, animate, demo, sweep;  // the commands that take it

  bool TakenBy(FigureCommand command) const;
};
std::span<const FigureOptionSpec> FigureOptionSpecs();

// The default of an option for a command, as text for --help and the README ("300", "paper",
// "3.5x3.5in"), or "" when it has none worth stating.
std::string DefaultText(FigureCommand command, std::string_view option);

struct FigureRequest {
  FigureCommand command = FigureCommand::kPortrait;
  // Page.
  figure::StyleName style = figure::StyleName::kPaper;
  double width_in = figure::kSingleColumnIn;
  double height_in = figure::kSingleColumnIn;
  double dpi = figure::kDefaultDpi;
  // Camera of the 3D views, degrees.
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;
  // Labels: in the file (false), or typeset by LaTeX from an overlay (--text latex, PDF only).
  bool latex_text = false;
  // Rendering.
  render::Backend backend = render::Backend::kAuto;
  std::size_t max_framebuffer_mib = render::RenderOptions{}.max_framebuffer_mib;
  // portrait
  int orbits = 0;              // per family
  std::vector<double> levels;  // U, instead of orbits
  bool legend = true;
  bool class_labels = true;
  plot::Projection projection = plot::Projection::kOrthographic;
  // spinup
  bool log_omega = false;
  std::optional<double> omega_min, omega_max;  // rad/s
  std::optional<bool> symlog_torque;           // --torque-scale; none: auto
  // animate
  AnimationView view = AnimationView::kNutation;
  int fps = 30;
  double duration_s = 10.0;
  std::optional<double> periods, t_end;
  std::optional<Eigen::Vector3d> from, from2;
  std::optional<int> still;

  // "style=paper size=3.5x3.5in dpi=300 px=1050x1050 camera=50,20" and what else differs from
  // the defaults: for provenance (PNG text chunks).
  std::string Describe() const;
};

// The defaults of a command's figure: portrait 3.5 in square, 300 dpi, paper, camera 50,20,
// 4 orbits per family; spinup 3.5 × 2.6 in, 300 dpi, paper; animate 1280 × 720 px (6.4 × 3.6 in
// at 200 dpi), color, camera 35,22; demo 3.5 in square at 100 dpi; sweep 3.5 × 2.8 in, 300 dpi,
// paper.
FigureRequest DefaultFigureRequest(FigureCommand command);

// One option as written: its name without dashes and its value as text ("true" for a flag given
// on a command line; a manifest's true/false for a flag). `where` prefixes messages.
struct RequestOption {
  std::string name;
  std::string value;
};
struct RequestSource {
  std::string where;          // "" on the command line, "FILE:LINE:COLUMN: case 'NAME'"
  bool command_line = false;  // options are shown as "--name" (else "name =")
};

FigureRequest ParseFigureRequest(FigureCommand command, const std::vector<RequestOption>& options,
                                 const RequestSource& source);

// Throws the request's InputError when `still` is not a frame of an animation of
// `frame_count` frames.
void CheckStill(const FigureRequest& request, int frame_count, const RequestSource& source);

// The request's page in pixels, and the render options it asks for: animation frames are
// drawn with 4× MSAA alone (viewed at 1:1), figures with the renderer's automatic supersampling.
render::PixelSize RequestPixels(const FigureRequest& request);
render::RenderOptions RenderOptionsOf(const FigureRequest& request);

}  // namespace gyrophase
