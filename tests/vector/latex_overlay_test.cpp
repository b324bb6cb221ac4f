// The LaTeX overlay's text (vector/latex_overlay.h): labels as LaTeX, symbols as math.

#include "vector/latex_overlay.h"

#include <gtest/gtest.h>

namespace gyrophase::vector {
namespace {

TEST(LatexOverlay, SymbolsBecomeMathAndSpecialsAreEscaped) {
  EXPECT_EQ(LatexText("minimum of U₂"), "minimum of $U_{2}$");
  EXPECT_EQ(LatexText("x"), "$x$");  // a one-letter label is a symbol
  EXPECT_EQ(LatexText("Ω (rad/s)"), "$\\Omega $ (rad/s)");
  EXPECT_EQ(LatexText("×10⁻⁵"), "$\\times 10^{-5}$");
  EXPECT_EQ(LatexText("mean σ̇ = −0.07 rad/s"), "mean $\\dot{\\sigma}$ = $-0.07$ rad/s");
  EXPECT_EQ(LatexText("Im N₁(jΩ), N/m"), "Im $N_{1}$(j$\\Omega $), N/m");
  EXPECT_EQ(LatexText("a_b 50% #1 {c} & d"), "a\\_b 50\\% \\#1 \\{c\\} \\& d");
  EXPECT_EQ(LatexText("ξ₃"), "$\\xi _{3}$");
  EXPECT_EQ(LatexText("separatrix (1)"), "separatrix (1)");
}

}  // namespace
}  // namespace gyrophase::vector
