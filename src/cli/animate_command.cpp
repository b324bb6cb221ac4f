// gyrophase animate [SCENE] -o OUT [--view nutation|drift|spinup|compare] [--still K]
//   [figure options]
// Animations of the nutation, the σ drift and the spin-up (pipeline/animation.h), written as
// MP4, GIF or a directory of PNG frames (io/frame_output.h); --still K writes frame K alone as
// a PNG, with exactly the pixels of frame K of the animation, or as a vector file (PDF, SVG,
// EPS, PS: vector/vector_writer.h) of the same figure. The options are the figure
// vocabulary of pipeline/figure_request.h.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/command.h"
#include "cli/figure_options.h"
#include "cli/scene_options.h"
#include "cli/validity_guard.h"
#include "io/frame_output.h"
#include "io/png.h"
#include "model/error.h"
#include "pipeline/animation.h"
#include "pipeline/scene_figures.h"
#include "pipeline/scene_validity.h"
#include "render/context.h"
#include "render/renderer.h"

namespace gyrophase::cli {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct AnimateArguments {
  std::unique_ptr<SceneCliOptions> scene;
  std::optional<std::string> output;
  std::unique_ptr<FigureCliOptions> figure;
  std::unique_ptr<ValidityGuard> validity;
};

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
  const FigureRequest request = args.figure->Request();
  const AnimationOptions o = AnimationOptionsOf(request);
  const render::RenderOptions render_options = RenderOptionsOf(request);

  // Claim the output before the work, so that a bad path fails fast.
  std::optional<FigureOutput> still_file;
  std::optional<FrameOutput> frames_out;
  if (!request.still && args.figure->LayoutReport())
    throw InputError("--layout-report " + *args.figure->LayoutReport() +
                     ": allowed: only with --still K (the audit of one frame)");
  if (request.still) {
    still_file.emplace(*args.output, request, args.figure->LayoutReport());
  } else {
    FrameOutputKindOf(*args.output);
  }

  const auto t0 = Clock::now();
  const Scene scene = args.scene->Load();
  // The spinup view integrates the rotor's averaged equations; the others follow the portrait.
  const Validity validity = ValidityOfScene(
      scene, o.view == AnimationView::kSpinUp ? ValidityScope::kRotor : ValidityScope::kPortrait);
  args.validity->Check(validity);
  const auto provenance = FigureProvenance(scene, request);
  const Animation animation = MakeAnimation(scene, o);
  const double simulate_s = Since(t0);
  CheckStill(request, animation.FrameCount(), {"", true});

  if (request.still) {
    const figure::FontSet fonts;
    still_file->Write(animation.Frame(*request.still, fonts), provenance);
    std::cout << "animate: frame " << *request.still << " of " << animation.FrameCount() << " -> "
              << *args.output << "\n";
    args.validity->Finish(validity);
    return;
  }
  const auto context = render::MakeContext(request.backend);
  render::Renderer renderer(*context);

  const render::PixelSize size = RequestPixels(request);
  frames_out.emplace(*args.output, size.width, size.height, o.fps, provenance);
  Progress progress(animation.FrameCount());
  double build_s = 0.0, draw_s = 0.0, readback_s = 0.0;
  const auto t1 = Clock::now();
  for (int k = 0; k < animation.FrameCount(); ++k) {
    const auto b = Clock::now();
    const figure::Figure frame = animation.Frame(k, renderer.fonts());
    build_s += Since(b);
    render::RenderTimings timings;
    frames_out->Add(renderer.Render(frame, render_options, &timings));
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
  args.validity->Finish(validity);
}

}  // namespace

void RegisterAnimateCommand(CLI::App& app) {
  auto args = std::make_shared<AnimateArguments>();
  CLI::App* cmd = app.add_subcommand(
      "animate",
      "Animations of the nutation (body frame), the sigma drift (suspension frame), the drift of "
      "a centre orbit against a seam orbit, and the spin-up, as MP4, GIF or PNG frames.");
  args->scene = std::make_unique<SceneCliOptions>(*cmd);
  cmd->add_option(
      "-o,--output", args->output,
      "OUT.mp4 (H.264), OUT.gif, or OUT/ (PNG frames + frames.txt); with --still: FILE.png, "
      ".pdf, .svg, .eps or .ps");
  args->figure = std::make_unique<FigureCliOptions>(*cmd, FigureCommand::kAnimate);
  args->validity = std::make_unique<ValidityGuard>(*cmd, ValidityGuard::Policy::kRefuseInvalid);
  cmd->callback([args] { Run(*args); });
}

}  // namespace gyrophase::cli
