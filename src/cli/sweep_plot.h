#pragma once
// --plot FILE of gyrophase sweep and sweep-merge: the atlas (sweep/sweep_atlas.h) of the table,
// drawn with the page options (FigureCliOptions of FigureCommand::kSweep) and written as PNG,
// PDF, SVG or EPS by extension, with the provenance of the sweep's base scene.

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/figure_options.h"
#include "model/scene.h"
#include "sweep/sweep_atlas.h"

namespace gyrophase::cli {

class SweepPlotOptions {
 public:
  explicit SweepPlotOptions(CLI::App& command);
  bool Given() const { return plot_.has_value(); }
  // Before the work: the request parsed and the target claimed (InputError on bad options or an
  // unwritable target; figure options without --plot are refused).
  void Prepare();
  // After the work: draws and writes the atlas; returns the report line ("Figure: …").
  std::string Write(const std::vector<sweep::SweepColumn>& columns,
                    const std::vector<sweep::SweepRow>& rows,
                    const std::vector<sweep::AtlasAxis>& axes, const Scene& scene);
  const std::optional<std::string>& Target() const { return plot_; }

 private:
  std::optional<std::string> plot_;
  std::optional<std::string> by_;
  std::unique_ptr<FigureCliOptions> figure_;
  std::optional<FigureRequest> request_;
  std::optional<FigureOutput> output_;
};

}  // namespace gyrophase::cli
