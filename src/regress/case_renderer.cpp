#include "regress/case_renderer.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "figure/demo_figure.h"
#include "figure/figure_style.h"
#include "figure/text_layout.h"
#include "figure/view.h"
#include "io/scene_file.h"
#include "model/error.h"
#include "pipeline/animation.h"
#include "pipeline/scene_figures.h"
#include "plot/portrait_figure.h"
#include "plot/spinup_figure.h"
#include "regress/case_options.h"
#include "render/context.h"
#include "render/renderer.h"

namespace gyrophase::regress {
namespace {

// gyrophase's rendering version: part of the environment key (environment_key.h). Bump it when
// a change of the renderer is meant to change pixels, so that old baselines are reported as
// another environment rather than as mismatches.
constexpr int kRenderingVersion = 1;

[[noreturn]] void BadOption(const Case& c, const std::string& key, const std::string& value,
                            const std::string& allowed) {
  throw InputError(c.where + ": case '" + c.name + "' option " + key + " = \"" + value +
                   "\": allowed: " + allowed);
}

Scene CaseScene(const std::optional<std::filesystem::path>& scene_file) {
  return LoadScene(scene_file ? std::optional<std::string>(scene_file->string()) : std::nullopt);
}

figure::FigureStyle StyleOption(const Case& c, const std::string& fallback) {
  const std::string name = StringOption(c, "style", fallback);
  if (name != "paper" && name != "color") BadOption(c, "style", name, "paper, color");
  return figure::MakeStyle(figure::ParseStyleName(name));
}

// `size` as the CLI's --size ("2in", "7x5in", "89mm"); `dpi` a positive resolution.
struct CasePage {
  double width_in, height_in, dpi;
};
CasePage PageOptions(const Case& c, double width_in, double height_in) {
  if (c.options.contains("size")) {
    const std::string size = StringOption(c, "size", "");
    try {
      const figure::PageSizeIn page = figure::ParsePageSize(size);
      width_in = page.width_in;
      height_in = page.height_in;
    } catch (const InputError& e) {
      throw InputError(c.where + ": case '" + c.name + "' option " + e.what());
    }
  }
  const double dpi = NumberOption(c, "dpi", figure::kDefaultDpi);
  if (!(std::isfinite(dpi) && dpi > 0.0))
    BadOption(c, "dpi", std::to_string(dpi), "a positive resolution");
  return {width_in, height_in, dpi};
}

// `key` as the CLI's --view (animate: --camera): "AZ,EL" in degrees, -90 <= EL <= 90.
std::pair<double, double> ViewOption(const Case& c, const std::string& key, double azimuth_deg,
                                     double elevation_deg) {
  if (!c.options.contains(key)) return {azimuth_deg, elevation_deg};
  const std::string text = StringOption(c, key, "");
  const auto angles = figure::ParseViewAngles(text);
  if (!angles) BadOption(c, key, text, "\"AZ,EL\" in degrees, -90 <= EL <= 90, e.g. \"35,22\"");
  return *angles;
}

constexpr figure::Font kFonts[] = {figure::Font::kSans, figure::Font::kSansOblique,
                                   figure::Font::kSerif, figure::Font::kSerifItalic};

// The GL renderer behind every figure kind; the context is made on first use.
class FigureCaseRenderer final : public CaseRenderer {
 public:
  EnvironmentInputs Environment() override {
    Start();
    using GetString = const unsigned char* (*)(unsigned int);
    const auto get_string = reinterpret_cast<GetString>(context_->GetProcAddress("glGetString"));
    if (get_string == nullptr) throw std::runtime_error("glGetString is not available");
    constexpr unsigned int kGlRenderer = 0x1F01, kGlVersion = 0x1F02;  // GL_RENDERER, GL_VERSION
    auto text = [&](unsigned int name) {
      const unsigned char* s = get_string(name);
      return s == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(s));
    };
    EnvironmentInputs in;
    in.gl_renderer = text(kGlRenderer);
    in.gl_version = text(kGlVersion);
    const char* width = std::getenv("LP_NATIVE_VECTOR_WIDTH");
    in.vector_width = width == nullptr ? "unset" : width;
    in.freetype_version = FreeTypeVersion();
    for (figure::Font font : kFonts)
      in.font_files.push_back(std::filesystem::path(figure::kDejaVuDirectory) /
                              figure::FontSet::FileName(font));
    in.rendering_version = kRenderingVersion;
    return in;
  }

  figure::Image Render(const Case& c,
                       const std::optional<std::filesystem::path>& scene_file) override {
    if (c.kind == "demo") {
      RequireKnownOptions(c, {"width_in", "height_in", "dpi"});
      const figure::Figure demo =
          figure::DemoFigure(NumberOption(c, "width_in", 3.5), NumberOption(c, "height_in", 3.5),
                             NumberOption(c, "dpi", 100.0));
      Start();
      return renderer_->Render(demo);
    }
    if (c.kind == "portrait") return RenderPortrait(c, scene_file);
    if (c.kind == "spinup") return RenderSpinUp(c, scene_file);
    if (c.kind == "animation-frame") return RenderAnimationFrame(c, scene_file);
    throw std::runtime_error("case kind " + c.kind + " not available yet (case '" + c.name +
                             "' at " + c.where + ")");
  }

 private:
  // As `gyrophase portrait SCENE -o F.png [--orbits N] [--style S] [--size Z] [--dpi D]
  // [--view AZ,EL] [--no-legend] [--no-labels]`: PortraitFigureOfScene, rendered as
  // FigureOutput does (RenderOptions{}).
  figure::Image RenderPortrait(const Case& c,
                               const std::optional<std::filesystem::path>& scene_file) {
    RequireKnownOptions(c, {"style", "size", "dpi", "view", "orbits", "legend", "labels"});
    PortraitOptions portrait;
    portrait.orbits_per_family =
        static_cast<int>(IntegerOption(c, "orbits", plot::kFigureOrbitsPerFamily, 0, 1000));
    plot::PortraitFigureOptions o;
    o.style = StyleOption(c, "paper");
    const CasePage page = PageOptions(c, figure::kSingleColumnIn, figure::kSingleColumnIn);
    o.width_in = page.width_in;
    o.height_in = page.height_in;
    o.dpi = page.dpi;
    std::tie(o.azimuth_deg, o.elevation_deg) =
        ViewOption(c, "view", plot::kPortraitAzimuthDeg, plot::kPortraitElevationDeg);
    o.legend = BooleanOption(c, "legend", true);
    o.class_labels = BooleanOption(c, "labels", true);
    const figure::Figure f = PortraitFigureOfScene(CaseScene(scene_file), portrait, o);
    Start();
    return renderer_->Render(f, render::RenderOptions{});
  }

  // As `gyrophase spinup SCENE -o F.png [--style S] [--size Z] [--dpi D] [--log-omega]`.
  figure::Image RenderSpinUp(const Case& c,
                             const std::optional<std::filesystem::path>& scene_file) {
    RequireKnownOptions(c, {"style", "size", "dpi", "log_omega"});
    plot::SpinUpFigureOptions o;
    o.style = StyleOption(c, "paper");
    const CasePage page = PageOptions(c, figure::kSingleColumnIn, plot::kSpinUpHeightIn);
    o.width_in = page.width_in;
    o.height_in = page.height_in;
    o.dpi = page.dpi;
    o.log_omega = BooleanOption(c, "log_omega", false);
    const figure::Figure f = SpinUpFigureOfScene(CaseScene(scene_file), o);
    Start();
    return renderer_->Render(f, render::RenderOptions{});
  }

  // As `gyrophase animate SCENE --view V --still FRAME [--fps F] [--duration S] [--periods N]
  // [--width W --height H] [--dpi D] [--style S] [--camera AZ,EL]` (option `camera`): frame
  // FRAME of MakeAnimation, rendered as animate_command.cpp does (supersample 1).
  figure::Image RenderAnimationFrame(const Case& c,
                                     const std::optional<std::filesystem::path>& scene_file) {
    RequireKnownOptions(c, {"view", "frame", "fps", "duration", "periods", "width", "height", "dpi",
                            "style", "camera"});
    AnimationOptions o;
    const std::string view = StringOption(c, "view", "nutation");
    try {
      o.view = ParseAnimationView(view);
    } catch (const InputError&) {
      BadOption(c, "view", view, "nutation, drift, spinup, compare");
    }
    o.fps = static_cast<int>(IntegerOption(c, "fps", 30, 1, 1000));
    o.duration_s = NumberOption(c, "duration", 10.0);
    if (c.options.contains("periods")) o.periods = NumberOption(c, "periods", 2.0);
    const auto width = static_cast<double>(IntegerOption(c, "width", 1280, 1, 16384));
    const auto height = static_cast<double>(IntegerOption(c, "height", 720, 1, 16384));
    const double dpi = NumberOption(c, "dpi", 200.0);
    if (!(std::isfinite(dpi) && dpi > 0.0))
      BadOption(c, "dpi", std::to_string(dpi), "a positive resolution");
    o.figure.style = StyleOption(c, "color");
    o.figure.width_in = width / dpi;
    o.figure.height_in = height / dpi;
    o.figure.dpi = dpi;
    std::tie(o.figure.azimuth_deg, o.figure.elevation_deg) =
        ViewOption(c, "camera", o.figure.azimuth_deg, o.figure.elevation_deg);
    const Scene scene = CaseScene(scene_file);
    const Animation animation = [&] {
      try {
        return MakeAnimation(scene, o);
      } catch (const InputError& e) {
        throw InputError(c.where + ": case '" + c.name + "': " + e.what());
      }
    }();
    const std::int64_t frame =
        IntegerOption(c, "frame", 0, 0, static_cast<std::int64_t>(animation.FrameCount()) - 1);
    Start();
    render::RenderOptions render;
    render.supersample = 1;
    return renderer_->Render(animation.Frame(static_cast<int>(frame), renderer_->fonts()), render);
  }

  void Start() {
    if (context_) return;
    context_ = render::MakeContext(render::Backend::kAuto);
    renderer_ = std::make_unique<render::Renderer>(*context_);
  }

  std::unique_ptr<render::RenderContext> context_;
  std::unique_ptr<render::Renderer> renderer_;
};

}  // namespace

std::unique_ptr<CaseRenderer> MakeFigureCaseRenderer() {
  return std::make_unique<FigureCaseRenderer>();
}

}  // namespace gyrophase::regress
