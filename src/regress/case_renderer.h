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
  virtual figure::Image Render(const Case& c,
                               const std::optional<std::filesystem::path>& scene_file) = 0;
};

// gyrophase's own figures, by case kind (manifest.h kCaseKinds):
//   portrait         the phase portrait of the scene, as `gyrophase portrait -o` draws it
//                    (pipeline/scene_figures.h); options style (paper), size ("3.5in", as
//                    --size), dpi (300), view ("AZ,EL", default 50,20), orbits (4, per family),
//                    legend (true), labels (true: the class labels 1, 2, 3)
//   spinup           the spin-up figure of the scene, as `gyrophase spinup -o`; options style
//                    (paper), size ("3.5x2.6in"), dpi (300), log_omega (false)
//   animation-frame  one frame of an animation view, exactly as `gyrophase animate --still
//                    FRAME` draws it (animation/animation.h, supersample 1); options view
//                    (nutation | drift | compare | spinup), frame (0), fps (30), duration (10,
//                    s), periods (2), width, height (1280, 720 px), dpi (200), style (color),
//                    camera ("AZ,EL", default 35,22)
//   demo             the renderer's demo figure (figure/demo_figure.h), a smoke test of the
//                    rendering environment; options width_in, height_in (3.5), dpi (100)
// A kind this renderer does not draw throws std::runtime_error "case kind X not available
// yet" (an internal error, exit status 1). The GL context (render/context.h, OSMesa or EGL) is
// made on first use; Environment() reads its GL_RENDERER and GL_VERSION, the DejaVu font files
// the renderer loads, FreeType's version and LP_NATIVE_VECTOR_WIDTH as pinned by MakeContext.
std::unique_ptr<CaseRenderer> MakeFigureCaseRenderer();

}  // namespace gyrophase::regress
