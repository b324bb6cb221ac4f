#include "vector/latex_overlay.h"

#include <cmath>
#include <cstddef>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <variant>

#include "figure/view.h"

namespace gyrophase::vector {
namespace {

const std::map<char32_t, const char*>& Greek() {
  static const std::map<char32_t, const char*> greek = {
      {U'α', "\\alpha"},   {U'β', "\\beta"},   {U'γ', "\\gamma"},  {U'δ', "\\delta"},
      {U'ε', "\\epsilon"}, {U'ζ', "\\zeta"},   {U'η', "\\eta"},    {U'θ', "\\theta"},
      {U'κ', "\\kappa"},   {U'λ', "\\lambda"}, {U'μ', "\\mu"},     {U'ν', "\\nu"},
      {U'ξ', "\\xi"},      {U'π', "\\pi"},     {U'ρ', "\\rho"},    {U'σ', "\\sigma"},
      {U'τ', "\\tau"},     {U'φ', "\\varphi"}, {U'χ', "\\chi"},    {U'ψ', "\\psi"},
      {U'ω', "\\omega"},   {U'Γ', "\\Gamma"},  {U'Δ', "\\Delta"},  {U'Θ', "\\Theta"},
      {U'Λ', "\\Lambda"},  {U'Ξ', "\\Xi"},     {U'Π', "\\Pi"},     {U'Σ', "\\Sigma"},
      {U'Φ', "\\Phi"},     {U'Ψ', "\\Psi"},    {U'Ω', "\\Omega"},  {U'×', "\\times"},
      {U'−', "-"},         {U'·', "\\cdot"},   {U'≈', "\\approx"}, {U'°', "^{\\circ}"},
      {U'⟨', "\\langle"},  {U'⟩', "\\rangle"}, {U'≤', "\\le"},     {U'≥', "\\ge"}};
  return greek;
}

int Subscript(char32_t c) {
  if (c >= U'₀' && c <= U'₉') return static_cast<int>(c - U'₀');
  return -1;
}

// Superscript digits and minus: their ASCII, or 0.
char Superscript(char32_t c) {
  switch (c) {
    case U'⁰':
      return '0';
    case U'¹':
      return '1';
    case U'²':
      return '2';
    case U'³':
      return '3';
    case U'⁻':
      return '-';
    default:
      if (c >= U'⁴' && c <= U'⁹') return static_cast<char>('4' + (c - U'⁴'));
      return 0;
  }
}

std::string Utf8(char32_t c) {
  std::string out;
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
  return out;
}

std::string EscapedAscii(char c) {
  switch (c) {
    case '#':
    case '$':
    case '%':
    case '&':
    case '_':
    case '{':
    case '}':
      return std::string("\\") + c;
    case '~':
      return "\\textasciitilde{}";
    case '^':
      return "\\textasciicircum{}";
    case '\\':
      return "\\textbackslash{}";
    default:
      return std::string(1, c);
  }
}

bool IsLatinLetter(char32_t c) { return (c >= U'a' && c <= U'z') || (c >= U'A' && c <= U'Z'); }

}  // namespace

std::string LatexText(std::string_view utf8) {
  const std::u32string text = figure::DecodeUtf8(utf8);
  if (text.size() == 1 && IsLatinLetter(text[0])) return "$" + Utf8(text[0]) + "$";
  std::string out;
  bool math = false;
  const auto open = [&] {
    if (!math) out += "$";
    math = true;
  };
  const auto close = [&] {
    if (math) out += "$";
    math = false;
  };
  const auto& greek = Greek();
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char32_t c = text[i];
    const bool scripted =
        i + 1 < text.size() && (Subscript(text[i + 1]) >= 0 || Superscript(text[i + 1]) != 0);
    const bool dotted = i + 1 < text.size() && text[i + 1] == U'\u0307';
    if (Subscript(c) >= 0 || Superscript(c) != 0) {
      open();
      const bool sub = Subscript(c) >= 0;
      out += sub ? "_{" : "^{";
      while (i < text.size() && (sub ? Subscript(text[i]) >= 0 : Superscript(text[i]) != 0)) {
        out += sub ? static_cast<char>('0' + Subscript(text[i])) : Superscript(text[i]);
        ++i;
      }
      --i;
      out += "}";
    } else if (auto g = greek.find(c); g != greek.end()) {
      open();
      const std::string symbol = g->second;
      out += dotted ? "\\dot{" + symbol + "}" : symbol + (symbol[0] == '\\' ? " " : "");
      if (dotted) ++i;
    } else if (IsLatinLetter(c) && (scripted || dotted)) {
      open();
      out += dotted ? "\\dot{" + Utf8(c) + "}" : Utf8(c);
      if (dotted) ++i;
    } else if (c < 0x80) {
      // A number stays in the math it follows (−0.07, 10⁻⁵); anything else ends it.
      if (math && !((c >= U'0' && c <= U'9') ||
                    (c == U'.' && i > 0 && text[i - 1] >= U'0' && text[i - 1] <= U'9')))
        close();
      out += EscapedAscii(static_cast<char>(c));
    } else {
      close();
      out += Utf8(c);
    }
  }
  close();
  return out;
}

std::string LatexOverlay(const figure::Figure& figure, const figure::FontSet& fonts,
                         const std::string& pdf_name, const std::string& creator) {
  const double W = figure.page.WidthPt(), H = figure.page.HeightPt();
  std::ostringstream out;
  out << std::setprecision(6) << std::fixed;
  out << "%% " << creator << ": the labels of " << pdf_name << " (\\input this file; set "
      << "\\svgwidth or \\svgscale to scale it)\n"
      << "\\begingroup%\n"
      << "  \\makeatletter%\n"
      << "  \\providecommand\\color[2][]{%\n"
      << "    \\errmessage{(gyrophase) Color is used for the text in this figure, but the "
         "package 'color' is not loaded}%\n"
      << "    \\renewcommand\\color[2][]{}}%\n"
      << "  \\providecommand\\rotatebox[2]{#2}%\n"
      << "  \\ifx\\svgwidth\\undefined%\n"
      << "    \\setlength{\\unitlength}{" << W << "bp}%\n"
      << "    \\ifx\\svgscale\\undefined\\relax\\else%\n"
      << "      \\setlength{\\unitlength}{\\svgscale\\unitlength}%\n"
      << "    \\fi%\n"
      << "  \\else%\n"
      << "    \\setlength{\\unitlength}{\\svgwidth}%\n"
      << "  \\fi%\n"
      << "  \\global\\let\\svgwidth\\undefined%\n"
      << "  \\global\\let\\svgscale\\undefined%\n"
      << "  \\makeatother%\n"
      << "  \\begin{picture}(1," << H / W << ")%\n"
      << "    \\put(0,0){\\includegraphics[width=\\unitlength]{" << pdf_name << "}}%\n";
  for (const figure::Item& item : figure.items) {
    const auto* text = std::get_if<figure::Text>(&item);
    if (!text || text->utf8.empty()) continue;
    const figure::GlyphRun run = fonts.Layout(text->font, text->utf8);
    const figure::PagePoint anchor = figure::ProjectInFrame(figure, text->view, text->anchor);
    // The baseline point at the label's horizontal anchor, rotated with it.
    const double angle = text->rotation_deg * M_PI / 180.0;
    const double dy = figure::AlignmentOffsetY(text->valign, run) * text->size_pt;
    const double x = anchor.x_pt + text->offset_x_pt - std::sin(angle) * dy;
    const double y = anchor.y_pt + text->offset_y_pt + std::cos(angle) * dy;
    const char* h = text->halign == figure::HAlign::kLeft    ? "l"
                    : text->halign == figure::HAlign::kRight ? "r"
                                                             : "";
    out << "    \\put(" << x / W << "," << y / W << "){";
    if (text->rotation_deg != 0.0) out << "\\rotatebox{" << text->rotation_deg << "}{";
    out << "\\makebox(0,0)[" << h << "b]{\\smash{\\color[rgb]{" << text->color.r << ","
        << text->color.g << "," << text->color.b << "}" << LatexText(text->utf8) << "}}";
    if (text->rotation_deg != 0.0) out << "}";
    out << "}%\n";
  }
  out << "  \\end{picture}%\n"
      << "\\endgroup%\n";
  return out.str();
}

}  // namespace gyrophase::vector
