#pragma once
// What renders the cases of a golden set: the one seam between the regression machinery
// (check.h) and gyrophase's figures. Tests plug in synthetic renderers; `gyrophase check`
// uses MakeFigureCaseRenderer().

#include <filesystem>
#include <memory>
#include <optional>

#include "regress/environment_key.h"
#include "regress/image.h"
#include "regress/manifest.h"

namespace gyrophase::regress {

class CaseRenderer {
 public:
  virtual ~CaseRenderer() = default;
  // What decides the pixels of Render: the GL context's strings, the fonts, FreeType, the
  // rendering version, and with `vector_cases` (the manifest has a case of format pdf) the
  // versions of Cairo and poppler. Called once per check, before any case is rendered.
  virtual EnvironmentInputs Environment(bool vector_cases) = 0;
  // Renders one case. `scene_file` is the case's scene resolved against the manifest's
  // directory (none: the built-in default scene). Bad options or scene: InputError (see
  // pipeline/figure_request.h); a failed render: std::runtime_error.
  virtual figure::Image Render(const Case& c,
                               const std::optional<std::filesystem::path>& scene_file) = 0;
};

// gyrophase's own figures. A case of kind K (manifest.h kCaseKinds: portrait, spinup, animate,
// demo) with options {name = value, ...} is exactly `gyrophase K SCENE --name value ...`: its
// options are the command's figure options (pipeline/figure_request.h), parsed by the same
// parser, and the figure is drawn by the same pipeline (pipeline/scene_figures.h); an animate
// case is the frame `still` (default 0), a demo case the renderer's demo figure. A case of
// format pdf is that figure written as `-o FILE.pdf` writes it (vector/vector_writer.h) and
// rasterised by pdftoppm at the case's dpi (pdf_raster.h). Bad options or scene: InputError
// naming the case's position. The GL context (render/context.h, OSMesa or
// EGL) is made on first use; Environment() reads its GL_RENDERER and GL_VERSION, the DejaVu
// font files the renderer loads, FreeType's version and LP_NATIVE_VECTOR_WIDTH as pinned by
// MakeContext.
std::unique_ptr<CaseRenderer> MakeFigureCaseRenderer();

}  // namespace gyrophase::regress
