#include "regress/case_renderer.h"

#include <cstdlib>
#include <stdexcept>

#include "figure/demo_figure.h"
#include "figure/text_layout.h"
#include "regress/case_options.h"
#include "render/context.h"
#include "render/renderer.h"

namespace gyrophase::regress {
namespace {

// gyrophase's rendering version: part of the environment key (environment_key.h). Bump it when
// a change of the renderer is meant to change pixels, so that old baselines are reported as
// another environment rather than as mismatches.
constexpr int kRenderingVersion = 1;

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

  Image Render(const Case& c, const std::optional<std::filesystem::path>&) override {
    if (c.kind == "demo") {
      RequireKnownOptions(c, {"width_in", "height_in", "dpi"});
      const figure::Figure demo =
          figure::DemoFigure(NumberOption(c, "width_in", 3.5), NumberOption(c, "height_in", 3.5),
                             NumberOption(c, "dpi", 100.0));
      Start();
      return renderer_->Render(demo);
    }
    // portrait, spinup and animation-frame: their figure builders are wired in here.
    throw std::runtime_error("case kind " + c.kind + " not available yet (case '" + c.name +
                             "' at " + c.where + ")");
  }

 private:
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
