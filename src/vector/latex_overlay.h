#pragma once
// LaTeX-typeset labels (--text latex): the figure's PDF without its text, and a `picture`
// overlay (FILE.pdf_tex) that places every label at its exact anchor in the document's own font,
// by the convention of Inkscape's PDF+LaTeX export:
//
//   \begin{figure} \def\svgwidth{\columnwidth} \input{portrait.pdf_tex} \end{figure}
//
// The overlay scales with \svgwidth (default: the figure's width, 1 bp per point) or \svgscale;
// it needs graphicx and (for coloured labels) xcolor. Each label is
//   \put(x, y){\rotatebox{angle}{\makebox(0,0)[h]{\smash{TEXT}}}}
// at its baseline point in units of the figure's width, with h = l, (centre) or r from the
// label's horizontal alignment; the baseline is where the figure's font puts it (a label
// aligned on its middle or top keeps DejaVu's cap height). TEXT is LatexText of the label.

#include <string>
#include <string_view>

#include "figure/figure.h"
#include "figure/text_layout.h"

namespace gyrophase::vector {

// A label as LaTeX: specials escaped; Greek letters, sub- and superscript digits, ×, −, ·, ≈
// and a combining dot as math ("U₂" → "$U_{2}$", "Ω" → "$\Omega$", "σ̇" → "$\dot{\sigma}$",
// "×10⁻⁵" → "$\times10^{-5}$"); a label of one Latin letter is a symbol: "x" → "$x$".
std::string LatexText(std::string_view utf8);

// The overlay for `figure` whose text-free PDF is `pdf_name` (the name \includegraphics sees,
// relative to the document: the file's own name, beside the overlay).
std::string LatexOverlay(const figure::Figure& figure, const figure::FontSet& fonts,
                         const std::string& pdf_name, const std::string& creator);

}  // namespace gyrophase::vector
