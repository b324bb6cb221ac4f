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
  // rendering version. Called once per check, before any case is rendered.
  virtual EnvironmentInputs Environment() = 0;
  // Renders one case. `scene_file` is the case's scene resolved against the manifest's
  // directory (none: the built-in default scene). Bad options or scene: InputError (see
  // case_options.h); a failed render: std::runtime_error.
  virtual Image Render(const Case& c, const std::optional<std::filesystem::path>& scene_file) = 0;
};

// gyrophase's own figures, by case kind (manifest.h kCaseKinds):
//   portrait         the phase portrait of the scene
//   spinup           the spin-up figure of the scene
//   animation-frame  one frame of an animation view
//   demo             the renderer's demo figure (figure/demo_figure.h), a smoke test of the
//                    rendering environment; options width_in, height_in (3.5), dpi (100)
// A kind whose figure is not built yet throws std::runtime_error "case kind X not available
// yet" (an internal error, exit status 1). The GL context (render/context.h, OSMesa or EGL) is
// made on first use; Environment() reads its GL_RENDERER and GL_VERSION, the DejaVu font files
// the renderer loads, FreeType's version and LP_NATIVE_VECTOR_WIDTH as pinned by MakeContext.
std::unique_ptr<CaseRenderer> MakeFigureCaseRenderer();

}  // namespace gyrophase::regress
