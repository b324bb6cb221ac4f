#include "regress/case_renderer.h"

#include <charconv>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>

#include "figure/text_layout.h"
#include "io/scene_file.h"
#include "model/error.h"
#include "pipeline/figure_request.h"
#include "pipeline/scene_figures.h"
#include "regress/pdf_raster.h"
#include "render/context.h"
#include "render/renderer.h"
#include "vector/vector_writer.h"

namespace gyrophase::regress {
namespace {

// gyrophase's rendering version: part of the environment key (environment_key.h). Bump it when
// a change of the renderer is meant to change pixels, so that old baselines are reported as
// another environment rather than as mismatches.
constexpr int kRenderingVersion = 1;

constexpr figure::Font kFonts[] = {figure::Font::kSans, figure::Font::kSansOblique,
                                   figure::Font::kSerif, figure::Font::kSerifItalic};

// A case option as the command line would write it: booleans "true"/"false", integers in
// decimal, floats in their shortest round-trip form, strings as they are.
std::string OptionText(const OptionValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) {
          return v;
        } else if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, double>) {
          char buffer[64];
          const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
          return ec == std::errc() ? std::string(buffer, end) : std::string("?");
        } else {
          return std::to_string(v);
        }
      },
      value);
}

// The GL renderer behind every figure kind; the context is made on first use.
class FigureCaseRenderer final : public CaseRenderer {
 public:
  EnvironmentInputs Environment(bool vector_cases) override {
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
    if (vector_cases) {
      in.cairo_version = vector::CairoVersion();
      in.poppler_version = PopplerVersion();
    }
    return in;
  }

  // As `gyrophase KIND SCENE OPTIONS` draws it: the case's options are the command's figure
  // options (pipeline/figure_request.h), parsed by the same parser.
  figure::Image Render(const Case& c,
                       const std::optional<std::filesystem::path>& scene_file) override {
    const std::optional<FigureCommand> command = ParseFigureCommand(c.kind);
    if (!command) throw std::runtime_error("case kind " + c.kind + " has no figure command");
    const RequestSource source{c.where + ": case '" + c.name + "'", false};
    std::vector<RequestOption> options;
    for (const auto& [key, value] : c.options) options.push_back({key, OptionText(value)});
    const FigureRequest request = ParseFigureRequest(*command, options, source);
    const Scene scene =
        LoadScene(scene_file ? std::optional<std::string>(scene_file->string()) : std::nullopt);
    Start();
    const figure::Figure figure = [&] {
      try {
        return SceneFigure(scene, request, renderer_->fonts(), source);
      } catch (const InputError& e) {
        const std::string message = e.what();
        if (message.rfind(source.where, 0) == 0) throw;
        throw InputError(source.where + ": " + message);
      }
    }();
    if (c.format == "pdf") {
      const vector::VectorMetadata metadata{"gyrophase check: case " + c.name, "gyrophase", ""};
      return RasterisePdf(
          vector::WriteVector(figure, vector::VectorFormat::kPdf, metadata, renderer_->fonts()),
          request.dpi, source.where);
    }
    return renderer_->Render(figure, RenderOptionsOf(request));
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
