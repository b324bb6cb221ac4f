#pragma once
// A CaseRenderer that draws synthetic figures (synthetic_images.h): each case renders the
// test figure with the variant the test sets for it, in an environment the test chooses.

#include <map>
#include <stdexcept>
#include <string>

#include "regress/case_renderer.h"
#include "synthetic_images.h"

namespace gyrophase::regress::testing {

class SyntheticRenderer final : public CaseRenderer {
 public:
  explicit SyntheticRenderer(EnvironmentInputs environment)
      : environment_(std::move(environment)) {}

  EnvironmentInputs Environment(bool) override { return environment_; }
  figure::Image Render(const Case& c, const std::optional<std::filesystem::path>&) override {
    ++renders;
    if (c.name == fail_on) throw std::runtime_error("synthetic render failure of " + c.name);
    if (auto it = images.find(c.name); it != images.end()) return it->second;
    auto it = variants.find(c.name);
    return TestFigure(it == variants.end() ? FigureVariant{} : it->second);
  }

  std::map<std::string, FigureVariant> variants;  // default: the base figure
  std::map<std::string, figure::Image> images;    // overrides variants
  std::string fail_on;                            // a case whose render throws
  int renders = 0;

 private:
  EnvironmentInputs environment_;
};

}  // namespace gyrophase::regress::testing
