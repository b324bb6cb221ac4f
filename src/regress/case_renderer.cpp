#include "regress/case_renderer.h"

#include <stdexcept>

namespace gyrophase::regress {
namespace {

// The figure builders and the GL renderer are wired in here as they land; until then every
// kind, and the GL environment, reports that it is not available.
class FigureCaseRenderer final : public CaseRenderer {
 public:
  EnvironmentInputs Environment() override {
    throw std::runtime_error(
        "the GL renderer is not available to gyrophase check yet, so the rendering "
        "environment is unknown");
  }
  Image Render(const Case& c, const std::optional<std::filesystem::path>&) override {
    throw std::runtime_error("case kind " + c.kind + " not available yet (case '" + c.name +
                             "' at " + c.where + ")");
  }
};

}  // namespace

std::unique_ptr<CaseRenderer> MakeFigureCaseRenderer() {
  return std::make_unique<FigureCaseRenderer>();
}

}  // namespace gyrophase::regress
