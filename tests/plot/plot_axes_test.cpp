// Styles, page sizes, ticks and the data-to-page map of the 2D plot axes.
#include "plot/plot_axes.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace gyrophase::plot
