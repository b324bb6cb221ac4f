#include "cli/sweep_plot.h"

#include "model/error.h"
#include "pipeline/scene_figures.h"

namespace gyrophase::cli {

SweepPlotOptions::SweepPlotOptions(CLI::App& command) {
  command.add_option("--plot", plot_,
                     "Draw the atlas: curves against one key, a map over two (FILE.png, .pdf, "
                     ".svg or .eps)");
  command
      .add_option("--plot-by", by_,
                  "What the atlas draws: topology, speeds, closed_loop (maps), speeds, drift, "
                  "closed_loop (curves); default: the first computed")
      ->check(CLI::IsMember({"topology", "speeds", "closed_loop", "drift"}));
  figure_ = std::make_unique<FigureCliOptions>(command, FigureCommand::kSweep);
}

void SweepPlotOptions::Prepare() {
  if (!plot_) {
    figure_->RequireNoneGiven("only with --plot FILE (without it sweep draws no figure)");
    if (by_) throw InputError("--plot-by " + *by_ + ": allowed: only with --plot FILE");
    return;
  }
  RequireFigureTarget("--plot", *plot_);
  request_ = figure_->Request();
  output_.emplace(*plot_, *request_, figure_->LayoutReport());
}

std::string SweepPlotOptions::Write(const std::vector<sweep::SweepColumn>& columns,
                                    const std::vector<sweep::SweepRow>& rows,
                                    const std::vector<sweep::AtlasAxis>& axes, const Scene& scene) {
  const std::optional<sweep::SweepQuantity> by = by_ ? sweep::ParseQuantity(*by_) : std::nullopt;
  const sweep::SweepAtlas atlas = sweep::AtlasOfTable(columns, rows, axes, by);
  const plot::AtlasFigureOptions options = AtlasFigureOptionsOf(*request_);
  const figure::Figure figure = atlas.map ? plot::AtlasMapFigure(*atlas.map, options)
                                          : plot::AtlasCurveFigure(*atlas.curve, options);
  output_->Write(figure, FigureProvenance(scene, *request_));
  return output_->Written();
}

}  // namespace gyrophase::cli
