#pragma once
// Vector figures: PDF, SVG and EPS from the same figure description the GL renderer draws
// (figure/figure.h), through Cairo, with hidden lines removed exactly (hidden_lines.h).
//
//   std::string pdf = WriteVector(figure, VectorFormat::kPdf, {"gyrophase 0.1.0", ...}, fonts);
//
// Page: the figure's size in inches × 72, in points (a 3.5 in figure is a 252 × 252 pt page);
// line widths, dashes, fonts, colours and positions as in the PNG (figure.h's units are points).
// Order: the items' order, as the GL renderer paints them: a sphere (a radial gradient of its
// Lambert shading, its outline) covers what came before it; each later curve or marker set is
// split into the parts hidden behind the spheres of its view, drawn first in its `behind` look
// (subdued, over the sphere) or not at all, and the visible parts, drawn over them. Curves are
// one path per visible or hidden run (miter joins, bevelled past a 120° turn, butt caps), text
// is the FontSet's glyph run of each label (DejaVu, embedded as subsets), markers the
// renderer's shapes (shaders/marker_fragment.glsl) with their edges centred on the outline.
// Meshes are drawn as flat-shaded triangles sorted back to front; they hide nothing.
//
// Determinism: no timestamps. The PDF's creation date is fixed at 2000-01-01T00:00:00 and the
// PostScript %%CreationDate comment is blanked, so the same figure gives the same bytes.
//
// Failure: InputError for an unknown format name (ParseVectorFormat); std::runtime_error if
// Cairo reports an error.

#include <optional>
#include <string>
#include <string_view>

#include "figure/figure.h"
#include "figure/text_layout.h"

namespace gyrophase::vector {

enum class VectorFormat { kPdf, kSvg, kEps, kPs };

// From a file name's extension (any case): .pdf, .svg, .eps, .ps; none for anything else.
std::optional<VectorFormat> VectorFormatOfFile(std::string_view path);

// What the file says about itself (PDF Title/Creator/Subject, SVG <metadata>, PS %%Title).
struct VectorMetadata {
  std::string title;    // e.g. "gyrophase portrait: default.toml"
  std::string creator;  // "gyrophase 0.1.0"
  std::string subject;  // the provenance: scene SHA-256, options
};

// The run-time version of Cairo, e.g. "1.16.0" (part of the golden set's environment key).
std::string CairoVersion();

// `with_text` false: every Text item left out (for a LaTeX overlay, latex_overlay.h).
std::string WriteVector(const figure::Figure& figure, VectorFormat format,
                        const VectorMetadata& metadata, const figure::FontSet& fonts,
                        bool with_text = true);

}  // namespace gyrophase::vector
