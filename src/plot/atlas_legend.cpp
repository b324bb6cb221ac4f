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

double EntryWidth(const AtlasLegendEntry& entry, const figure::FigureStyle& style,
                  const figure::FontSet& fonts) {
  return LegendSize({PlainEntry(entry)}, style, fonts, LegendLayout::kRow).width;
}

double RowPitch(const figure::FigureStyle& style, const figure::FontSet& fonts) {
  return LegendSize({{"", std::nullopt, std::nullopt}}, style, fonts, LegendLayout::kRow).height +
         kAtlasLegendRowGapPt;
}

// The swatch over its square marker sample at `at`: the fill's hatching and a muted rim.
void DrawSwatch(figure::Figure& figure, const figure::Point& at, const CategoryFill& fill,
                const figure::FigureStyle& style) {
  const double h = 0.5 * kSwatchSidePt;
  const figure::Rect square{at.x() - h, at.y() - h, kSwatchSidePt, kSwatchSidePt};
  AddCategoryFill(figure, square, fill, "legend");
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

}  // namespace

AtlasLegendLayout WrapAtlasLegend(const std::vector<AtlasLegendEntry>& entries, double max_width_pt,
                                  const figure::FigureStyle& style, const figure::FontSet& fonts) {
  AtlasLegendLayout layout;
  if (entries.empty()) return layout;
  std::vector<double> widths;
  for (const AtlasLegendEntry& entry : entries) widths.push_back(EntryWidth(entry, style, fonts));
  std::size_t columns = entries.size();
  for (; columns >= 1; --columns) {
    layout.column_widths.assign(columns, 0.0);
    for (std::size_t i = 0; i < entries.size(); ++i)
      layout.column_widths[i % columns] = std::max(layout.column_widths[i % columns], widths[i]);
    layout.width = kAtlasLegendColumnGapPt * static_cast<double>(columns - 1);
    for (double w : layout.column_widths) layout.width += w;
    if (layout.width <= max_width_pt) break;
    if (columns == 1) {
      layout.too_wide = true;
      break;
    }
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (i % columns == 0) layout.rows.emplace_back();
    layout.rows.back().push_back(entries[i]);
  }
  layout.height =
      static_cast<double>(layout.rows.size()) * RowPitch(style, fonts) - kAtlasLegendRowGapPt;
  return layout;
}

void DrawAtlasLegend(figure::Figure& figure, const AtlasLegendLayout& layout, double left,
                     double right, double top, const figure::FigureStyle& style,
                     const figure::FontSet& fonts) {
  const double pitch = RowPitch(style, fonts);
  const double x0 = std::max(left, right - layout.width);
  for (std::size_t r = 0; r < layout.rows.size(); ++r) {
    double x = x0;
    for (std::size_t c = 0; c < layout.rows[r].size(); ++c) {
      const AtlasLegendEntry& entry = layout.rows[r][c];
      const LegendEntry plain = PlainEntry(entry);
      figure::Rect box = LegendSize({plain}, style, fonts, LegendLayout::kRow);
      box.x = x;
      box.y = top - static_cast<double>(r) * pitch - box.height;
      const std::size_t first = figure.items.size();
      DrawLegend(figure, {plain}, box, style, fonts, LegendLayout::kRow);
      if (entry.swatch)
        for (std::size_t i = first; i < figure.items.size(); ++i)
          if (const auto* m = std::get_if<figure::MarkerSet>(&figure.items[i])) {
            const figure::Point at = m->positions.front();
            DrawSwatch(figure, at, *entry.swatch, style);
            break;
          }
      x += layout.column_widths[c] + kAtlasLegendColumnGapPt;
    }
  }
}

}  // namespace gyrophase::plot
