// gyrophase animate [SCENE] --view nutation|drift|spinup|compare -o OUT [--fps 30]
//   [--duration S] [--periods N | --t-end T] [--width W --height H] [--dpi D]
//   [--style paper|color] [--camera AZ,EL] [--from x,y,z [--from2 x,y,z]] [--still K]
//   [--backend B]
// Animations of the nutation, the σ drift and the spin-up (animation/animation.h), written as
// MP4, GIF or a directory of PNG frames (animation/frame_output.h); --still K writes frame K
// alone as a PNG, with exactly the pixels of frame K of the animation.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/command.h"
#include "cli/figure_options.h"
#include "io/frame_output.h"
#include "io/png.h"
#include "io/scene_file.h"
#include "model/error.h"
#include "pipeline/animation.h"
#include "render/context.h"
#include "render/renderer.h"

namespace gyrophase::cli {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct AnimateArguments {
  std::optional<std::string> scene;
  std::string view = "nutation";
  std::optional<std::string> output;
  int fps = 30;
  double duration = 10.0;
  std::optional<double> periods;
  std::optional<double> t_end;
  int width = 1280;
  int height = 720;
  double dpi = 200.0;
  std::string style = "color";
  std::vector<double> camera;
  std::vector<double> from, from2;
  std::optional<int> still;
  std::string backend = "auto";
};

Eigen::Vector3d Vector(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

// Progress on a terminal: a bar with frames, frames per second and the time left.
class Progress {
 public:
  explicit Progress(int total)
      : total_(total), terminal_(isatty(STDOUT_FILENO)), start_(Clock::now()) {}
  void Update(int done) {
    if (!terminal_) return;
    const double elapsed = Since(start_), rate = done / std::max(elapsed, 1e-9);
    const int width = 30, filled = total_ ? width * done / total_ : width;
    std::printf("\r[%s%s] %d/%d frames  %.1f fps  %.0f s left ", std::string(filled, '#').c_str(),
                std::string(width - filled, '.').c_str(), done, total_, rate,
                (total_ - done) / std::max(rate, 1e-9));
    std::fflush(stdout);
  }
  void Done() {
    if (terminal_) std::printf("\n");
  }

 private:
  int total_;
  bool terminal_;
  Clock::time_point start_;
};

void Run(const AnimateArguments& args) {
  if (!args.output) throw InputError("animate: -o OUT is required (OUT.mp4, OUT.gif or OUT/)");
  if (args.width <= 0 || args.height <= 0)
    throw InputError("--width/--height " + std::to_string(args.width) + "x" +
                     std::to_string(args.height) + ": allowed: positive pixel sizes");
  if (!(args.dpi > 0) || !std::isfinite(args.dpi)) throw InputError("--dpi: allowed: a number > 0");
  AnimationOptions o;
  o.view = ParseAnimationView(args.view);
  o.fps = args.fps;
  o.duration_s = args.duration;
  o.periods = args.periods;
  o.t_end = args.t_end;
  if (!args.from.empty()) o.from = Vector(args.from);
  if (!args.from2.empty()) o.from2 = Vector(args.from2);
  o.figure.style = figure::MakeStyle(figure::ParseStyleName(args.style));
  o.figure.width_in = args.width / args.dpi;
  o.figure.height_in = args.height / args.dpi;
  o.figure.dpi = args.dpi;
  if (!args.camera.empty()) {
    o.figure.azimuth_deg = args.camera[0];
    o.figure.elevation_deg = args.camera[1];
  }
  const render::Backend backend = render::ParseBackend(args.backend);

  // Provenance for PNG frames and stills (never a timestamp or a host name).
  FigureSettings settings;
  settings.style_name = o.figure.style.name;
  settings.style = o.figure.style;
  settings.width_in = o.figure.width_in;
  settings.height_in = o.figure.height_in;
  settings.dpi = o.figure.dpi;
  settings.azimuth_deg = o.figure.azimuth_deg;
  settings.elevation_deg = o.figure.elevation_deg;
  settings.backend = backend;
  settings.render.supersample = 1;  // 4× MSAA alone: video frames are viewed at 1:1
  // Claim the output before the work, so that a bad path fails fast.
  std::optional<AtomicFile> still_file;
  std::optional<FrameOutput> frames_out;
  if (args.still) {
    still_file.emplace(*args.output);
  } else {
    FrameOutputKindOf(*args.output);
  }

  const auto t0 = Clock::now();
  const Scene scene = LoadScene(args.scene);
  const auto provenance = FigureProvenance("animate --view " + args.view, scene, settings);
  const Animation animation = MakeAnimation(scene, o);
  const double simulate_s = Since(t0);
  if (args.still && (*args.still < 0 || *args.still >= animation.FrameCount()))
    throw InputError("--still " + std::to_string(*args.still) + ": allowed: a frame in [0, " +
                     std::to_string(animation.FrameCount() - 1) + "]");

  const auto context = render::MakeContext(backend);
  render::Renderer renderer(*context);
  if (args.still) {
    const figure::Image image =
        renderer.Render(animation.Frame(*args.still, renderer.fonts()), settings.render);
    const std::vector<std::uint8_t> png = io::EncodePng(image, provenance);
    std::ofstream(still_file->TemporaryPath(), std::ios::binary)
        .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    still_file->Commit();
    std::cout << "animate: frame " << *args.still << " of " << animation.FrameCount() << " -> "
              << *args.output << "\n";
    return;
  }

  const render::PixelSize size =
      render::PagePixels({o.figure.width_in, o.figure.height_in, o.figure.dpi});
  frames_out.emplace(*args.output, size.width, size.height, o.fps, provenance);
  Progress progress(animation.FrameCount());
  double build_s = 0.0, draw_s = 0.0, readback_s = 0.0;
  const auto t1 = Clock::now();
  for (int k = 0; k < animation.FrameCount(); ++k) {
    const auto b = Clock::now();
    const figure::Figure frame = animation.Frame(k, renderer.fonts());
    build_s += Since(b);
    render::RenderTimings timings;
    frames_out->Add(renderer.Render(frame, settings.render, &timings));
    draw_s += timings.draw_s;
    readback_s += timings.readback_s;
    progress.Update(k + 1);
  }
  frames_out->Finish();
  progress.Done();
  const double total_s = Since(t1);
  std::ostringstream summary;
  summary.precision(3);
  summary << "animate: " << animation.FrameCount() << " frames (" << size.width << "x"
          << size.height << ", " << o.fps << " fps) -> " << *args.output << " in "
          << total_s + simulate_s << " s (" << animation.FrameCount() / total_s
          << " frames/s): simulate " << simulate_s << " s, build " << build_s << " s, render "
          << draw_s << " s, read-back " << readback_s << " s, encode "
          << frames_out->EncodeSeconds() << " s (worker thread)\n"
          << "  " << animation.Summary() << "\n";
  std::cout << summary.str();
}

}  // namespace

void RegisterAnimateCommand(CLI::App& app) {
  auto args = std::make_shared<AnimateArguments>();
  CLI::App* cmd = app.add_subcommand(
      "animate",
      "Animations of the nutation (body frame), the sigma drift (suspension frame), the drift of "
      "a centre orbit against a seam orbit, and the spin-up, as MP4, GIF or PNG frames.");
  cmd->add_option("scene", args->scene, "Scene file (TOML); default: the built-in scene");
  cmd->add_option("--view", args->view, "nutation | drift | spinup | compare")
      ->capture_default_str();
  cmd->add_option(
      "-o,--output", args->output,
      "OUT.mp4 (H.264), OUT.gif, or OUT/ (PNG frames + frames.txt); with --still: a PNG");
  cmd->add_option("--fps", args->fps, "Frames per second")->capture_default_str();
  cmd->add_option("--duration", args->duration, "Length of the video, s")->capture_default_str();
  auto* periods =
      cmd->add_option("--periods", args->periods, "Physical span in nutation periods (default 2)");
  auto* t_end = cmd->add_option("--t-end", args->t_end,
                                "spinup: physical span, s (default: 5 spin-up time constants)");
  periods->excludes(t_end);
  cmd->add_option("--width", args->width, "Width, px")->capture_default_str();
  cmd->add_option("--height", args->height, "Height, px")->capture_default_str();
  cmd->add_option("--dpi", args->dpi, "Pixels per inch of the layout (line and text sizes)")
      ->capture_default_str();
  cmd->add_option("--style", args->style, "paper | color")->capture_default_str();
  cmd->add_option("--camera", args->camera, "Camera azimuth,elevation in degrees")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--from", args->from, "Start point x,y,z of n (body axes)")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--from2", args->from2, "compare: the second start point")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--still", args->still, "Write frame K alone as a PNG to -o");
  cmd->add_option("--backend", args->backend, "osmesa | egl | auto")->capture_default_str();
  cmd->callback([args] { Run(*args); });
}

}  // namespace gyrophase::cli
