// Styles, page sizes, ticks and the data-to-page map of the 2D plot axes.
#include "plot/plot_axes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "figure/figure_style.h"
#include "model/error.h"

namespace gyrophase::plot {
namespace {

TEST(FigureStyle, NamesParseAndUnknownOnesAreClearErrors) {
  EXPECT_EQ(figure::ParseStyleName("paper"), figure::StyleName::kPaper);
  EXPECT_EQ(figure::ParseStyleName("color"), figure::StyleName::kColor);
  try {
    figure::ParseStyleName("neon");
    ADD_FAILURE() << "no error for an unknown style";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'neon'"), std::string::npos) << message;
    EXPECT_NE(message.find("paper"), std::string::npos) << message;
    EXPECT_NE(message.find("color"), std::string::npos) << message;
  }
}

TEST(FigureStyle, PaperIsMonochromeAndClassesDifferByDashOrWeight) {
  const figure::FigureStyle paper = figure::MakeStyle(figure::StyleName::kPaper);
  const figure::PortraitLook& p = paper.portrait;
  for (const figure::CurveStyle* c : {&p.separatrix, &p.about_min, &p.about_max, &p.seam}) {
    EXPECT_EQ(c->front.color.r, c->front.color.g);
    EXPECT_EQ(c->front.color.g, c->front.color.b);
    ASSERT_TRUE(c->behind.has_value());  // the far side is drawn, subdued
    EXPECT_GT(c->behind->color.r, c->front.color.r);
  }
  EXPECT_GT(p.separatrix.front.width_pt, 2.0 * p.about_min.front.width_pt);  // emphasised
  EXPECT_FALSE(p.seam.front.dash_pt.empty());
  EXPECT_TRUE(p.about_min.front.dash_pt.empty());
}

TEST(PageSize, AcceptsJournalSizesInCommonUnits) {
  constexpr double kExact = 1e-12;
  const figure::PageSizeIn single = figure::ParsePageSize("3.5in");
  EXPECT_NEAR(single.width_in, 3.5, kExact);
  EXPECT_NEAR(single.height_in, 3.5, kExact);
  const figure::PageSizeIn wide = figure::ParsePageSize("7x5in");
  EXPECT_NEAR(wide.width_in, 7.0, kExact);
  EXPECT_NEAR(wide.height_in, 5.0, kExact);
  const figure::PageSizeIn both = figure::ParsePageSize("7inx127mm");
  EXPECT_NEAR(both.height_in, 5.0, kExact);
  EXPECT_NEAR(figure::ParsePageSize("180x120mm").width_in, 180.0 / 25.4, kExact);
  EXPECT_NEAR(figure::ParsePageSize("8.9cm").width_in, 8.9 / 2.54, kExact);
  EXPECT_NEAR(figure::ParsePageSize("252pt").width_in, 3.5, kExact);
  for (const char* bad :
       {"0in", "-1in", "3.5", "in", "3.5furlong", "7x", "x5in", "nanin", "infin", "3.5 in"}) {
    EXPECT_THROW(figure::ParsePageSize(bad), InputError) << bad;
  }
}

TEST(Ticks, LinearStepsAreOneTwoOrFiveTimesAPowerOfTen) {
  const Ticks t = LinearTicks(0.0, 108.0);
  EXPECT_EQ(t.major, (std::vector<double>{0, 20, 40, 60, 80, 100}));
  EXPECT_EQ(t.labels, (std::vector<std::string>{"0", "20", "40", "60", "80", "100"}));
  EXPECT_EQ(t.power_of_ten, 0);
  EXPECT_EQ(t.minor.size(), 16u);  // every 5 between the majors, up to 105
  const Ticks negative = LinearTicks(-250.0, 1020.0);
  EXPECT_EQ(negative.labels.front(), "−200");  // U+2212 MINUS SIGN
  EXPECT_EQ(negative.labels.back(), "1000");
  const Ticks small = LinearTicks(0.0, 0.0025);
  EXPECT_EQ(small.power_of_ten, -3);
  EXPECT_EQ(small.labels.back(), "2.5");
}

TEST(Ticks, LogarithmicAtDecadesWithMinorsBetween) {
  const Ticks wide = LogTicks(2.5, 720.0);
  EXPECT_EQ(wide.major, (std::vector<double>{10, 100}));
  EXPECT_EQ(wide.labels, (std::vector<std::string>{"10", "100"}));
  EXPECT_EQ(wide.minor.size(), 7u + 8u + 6u);  // 3..9, 20..90, 200..700
  const Ticks narrow = LogTicks(15.0, 300.0);  // under two decades: 2 and 5 as well
  EXPECT_EQ(narrow.major, (std::vector<double>{20, 50, 100, 200}));
  const Ticks tiny = LogTicks(1e-7, 1e-5);
  EXPECT_EQ(tiny.labels.front(), "10⁻⁷");
}

TEST(PlotAxes, MapsDataToThePlotArea) {
  const figure::Rect area{40.0, 30.0, 200.0, 100.0};
  const PlotAxes linear(area, {0.0, 100.0, AxisScale::kLinear, "Ω"},
                        {-1.0, 1.0, AxisScale::kLinear, "y"});
  constexpr double kExact = 1e-12;
  EXPECT_NEAR(linear.PageX(0.0), 40.0, kExact);
  EXPECT_NEAR(linear.PageX(25.0), 90.0, kExact);
  EXPECT_NEAR(linear.PageY(0.0), 80.0, kExact);
  const PlotAxes log(area, {1.0, 1000.0, AxisScale::kLog, "Ω"},
                     {0.0, 1.0, AxisScale::kLinear, "y"});
  EXPECT_NEAR(log.PageX(10.0), 40.0 + 200.0 / 3.0, 1e-9);
  EXPECT_NEAR(log.PageX(1000.0), 240.0, 1e-9);
  EXPECT_THROW(PlotAxes(area, {0.0, 10.0, AxisScale::kLog, ""}, {0.0, 1.0, AxisScale::kLinear, ""}),
               InputError);
  EXPECT_THROW(
      PlotAxes(area, {5.0, 5.0, AxisScale::kLinear, ""}, {0.0, 1.0, AxisScale::kLinear, ""}),
      InputError);
}

// The symmetric-log map written out from its definition, S(v) = sign(v) log10(1 + |v|/c):
// values v_k = ±c(10^k − 1) are evenly spaced on the page, and the axis is odd about 0.
TEST(PlotAxes, SymLogMapsEqualRatiosToEqualSteps) {
  const figure::Rect area{40.0, 30.0, 200.0, 120.0};
  const double c = 0.02;  // N/m
  const double top = c * (std::pow(10.0, 5.0) - 1.0);
  Axis y{-top, top, AxisScale::kSymLog, "y"};
  y.linear_threshold = c;
  const PlotAxes axes(area, {0.0, 1.0, AxisScale::kLinear, "x"}, y);
  // Exact in double up to the rounding of log10 and a few additions: 1e-9 pt is generous, and a
  // wrong transform (log of |v| alone, a missing 1 +) moves the points by whole points.
  constexpr double kPt = 1e-9;
  EXPECT_NEAR(axes.PageY(0.0), 90.0, kPt);
  EXPECT_NEAR(axes.PageY(top), 150.0, kPt);
  for (int k = 1; k <= 5; ++k) {
    const double v = c * (std::pow(10.0, k) - 1.0);
    EXPECT_NEAR(axes.PageY(v), 90.0 + 60.0 * k / 5.0, kPt) << k;
    EXPECT_NEAR(axes.PageY(-v), 90.0 - 60.0 * k / 5.0, kPt) << k;
  }
  const Ticks t = SymLogTicks(-3.0, 25.0, 0.2);
  EXPECT_EQ(t.major, (std::vector<double>{-2.0, -0.2, 0.0, 0.2, 2.0, 20.0}));
  EXPECT_EQ(t.labels, (std::vector<std::string>{"−2", "−0.2", "0", "0.2", "2", "20"}));
  EXPECT_EQ(SymLogTicks(0.0, 6e-4, 5e-5).labels.back(), "5×10⁻⁴");
  Axis bad = y;
  bad.linear_threshold = 0.0;
  EXPECT_THROW(PlotAxes(area, {0.0, 1.0, AxisScale::kLinear, ""}, bad), InputError);
}

// Neighbouring labels keep kTickLabelMinGapEm apart along short axes, measured with the real
// font; where there is room the density is the default one (LinearTicks' target 5).
TEST(PlotAxes, FittedTicksThinOutOnShortAxesOnly) {
  const figure::FontSet fonts;
  const double size_pt = 7.0;
  const Axis x{0.0, 5000.0, AxisScale::kLinear, "t"};
  EXPECT_EQ(FittedTicks(x, 400.0, true, size_pt, fonts).major, LinearTicks(0.0, 5000.0).major);
  for (double length : {20.0, 40.0, 60.0, 90.0}) {
    const Ticks t = FittedTicks(x, length, true, size_pt, fonts);
    ASSERT_GE(t.major.size(), 1u) << length;
    for (std::size_t i = 1; i < t.major.size(); ++i) {
      const double spacing = length * (t.major[i] - t.major[i - 1]) / 5000.0;
      const double half_widths =
          0.5 * (TextWidthPt(fonts, figure::Font::kSans, t.labels[i], size_pt) +
                 TextWidthPt(fonts, figure::Font::kSans, t.labels[i - 1], size_pt));
      EXPECT_GE(spacing - half_widths, kTickLabelMinGapEm * size_pt - 1e-9) << length;
    }
  }
  // A symlog axis keeps its 0 (the sign change) when it thins.
  Axis y{-5e4, 5e4, AxisScale::kSymLog, "y"};
  y.linear_threshold = 5e-5;
  const Ticks thin = FittedTicks(y, 60.0, false, size_pt, fonts);
  EXPECT_LT(thin.major.size(), SymLogTicks(-5e4, 5e4, 5e-5).major.size());
  EXPECT_NE(std::find(thin.major.begin(), thin.major.end(), 0.0), thin.major.end());
}

}  // namespace
}  // namespace gyrophase::plot
