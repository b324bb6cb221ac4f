#include "plot/atlas_legend.h"

#include <algorithm>
#include <numbers>

namespace gyrophase::plot {
namespace {

constexpr double kSwatchRimPt = 0.4;

// The plot_axes.h entry drawn for an atlas entry: a swatch becomes a square marker of its fill
// (its hatching and rim are drawn over it afterwards).
LegendEntry PlainEntry(const AtlasLegendEntry& entry) {
  if (!entry.swatch) return {entry.text, entry.line, entry.marker};
  const figure::MarkerStyle square{figure::MarkerShape::kSquare,
                                   kSwatchSidePt * std::numbers::sqrt2, entry.swatch->fill,
                                   entry.swatch->fill, 0.0};
  return {entry.text, std::nullopt, square};
}

std::vector<LegendEntry> PlainEntries(const std::vector<AtlasLegendEntry>& entries) {
  std::vector<LegendEntry> plain;
  for (const AtlasLegendEntry& e : entries) plain.push_back(PlainEntry(e));
  return plain;
}

double RowPitch(const figure::FigureStyle& style, const figure::FontSet& fonts) {
  return LegendSize({{"", std::nullopt, std::nullopt}}, style, fonts, LegendLayout::kRow).height +
         kAtlasLegendRowGapPt;
}

}  // namespace

AtlasLegendLayout WrapAtlasLegend(const std::vector<AtlasLegendEntry>& entries, double max_width_pt,
                                  const figure::FigureStyle& style, const figure::FontSet& fonts) {
  AtlasLegendLayout layout;
  for (const AtlasLegendEntry& entry : entries) {
    if (!layout.rows.empty()) {
      std::vector<AtlasLegendEntry> longer = layout.rows.back();
      longer.push_back(entry);
      if (LegendSize(PlainEntries(longer), style, fonts, LegendLayout::kRow).width <=
          max_width_pt) {
        layout.rows.back() = std::move(longer);
        continue;
      }
    }
    layout.rows.push_back({entry});
    layout.too_wide =
        layout.too_wide ||
        LegendSize({PlainEntry(entry)}, style, fonts, LegendLayout::kRow).width > max_width_pt;
  }
  if (!layout.rows.empty())
    layout.height =
        static_cast<double>(layout.rows.size()) * RowPitch(style, fonts) - kAtlasLegendRowGapPt;
  return layout;
}

void DrawAtlasLegend(figure::Figure& figure, const AtlasLegendLayout& layout, double left,
                     double right, double top, const figure::FigureStyle& style,
                     const figure::FontSet& fonts) {
  const double pitch = RowPitch(style, fonts);
  for (std::size_t r = 0; r < layout.rows.size(); ++r) {
    const std::vector<AtlasLegendEntry>& row = layout.rows[r];
    const std::vector<LegendEntry> plain = PlainEntries(row);
    figure::Rect box = LegendSize(plain, style, fonts, LegendLayout::kRow);
    box.x = std::max(left, right - box.width);
    box.y = top - static_cast<double>(r) * pitch - box.height;
    const std::size_t first = figure.items.size();
    DrawLegend(figure, plain, box, style, fonts, LegendLayout::kRow);
    // The samples' markers, in entry order (every swatch entry has one).
    std::vector<figure::Point> samples;
    for (std::size_t i = first; i < figure.items.size(); ++i)
      if (const auto* m = std::get_if<figure::MarkerSet>(&figure.items[i]))
        samples.push_back(m->positions.front());
    std::size_t sample = 0;
    for (const AtlasLegendEntry& entry : row) {
      if (!PlainEntry(entry).marker) continue;
      const figure::Point at = samples[sample++];
      if (!entry.swatch) continue;
      const double h = 0.5 * kSwatchSidePt;
      const figure::Rect square{at.x() - h, at.y() - h, kSwatchSidePt, kSwatchSidePt};
      AddCategoryFill(figure, square, *entry.swatch, "legend");
      figure::Polyline rim;
      rim.points = {figure::Point(square.x, square.y, 0.0),
                    figure::Point(square.x + square.width, square.y, 0.0),
                    figure::Point(square.x + square.width, square.y + square.height, 0.0),
                    figure::Point(square.x, square.y + square.height, 0.0)};
      rim.closed = true;
      rim.stroke = {style.muted_ink, kSwatchRimPt, {}, 0.0};
      rim.id = "legend";
      figure.items.emplace_back(std::move(rim));
    }
  }
}

}  // namespace gyrophase::plot
