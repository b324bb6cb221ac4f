#pragma once
// Composition of figure descriptions: panels placed side by side on one page.
//
// SideBySide puts the pages of `panels` next to each other, left to right, bottom-aligned: the
// result's page is Σ widths × max height at the common dpi, with the first panel's background.
// Every page-frame coordinate (points, anchors, clip rectangles) and every viewport of panel k
// is shifted right by the widths of the panels before it; view indices are renumbered. World
// coordinates are unchanged. The panels' static items (figure.h StaticLayer::items) come first,
// in panel order, then the rest, so the result's static layer is all of them (its key is left
// 0, for the owner of the figures to give); the notes are the panels' notes in order. Throws
// std::invalid_argument for panels of different dpi.

#include <vector>

#include "figure/figure.h"

namespace gyrophase::figure {

Figure SideBySide(const std::vector<Figure>& panels);

}  // namespace gyrophase::figure
